#include "test_support.h"

#include <sys/wait.h>

#include <array>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <sstream>

#include "sandbox/scenario_loader.h"

namespace carry::test {

std::string source_path(const std::string& relative) {
  return std::string(CARRY_SOURCE_DIR) + "/" + relative;
}

std::string temp_dir(const std::string& name) {
  namespace fs = std::filesystem;
  const fs::path p = fs::temp_directory_path() / ("carry_test_" + name);
  fs::remove_all(p);
  fs::create_directories(p);
  return p.string();
}

std::string read_text(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  std::stringstream s;
  s << in.rdbuf();
  return s.str();
}

Exec run_carry(const std::string& args) {
  Exec e;
  const std::string cmd = std::string("'") + CARRY_EXE + "' " + args + " 2>&1";
  FILE* p = popen(cmd.c_str(), "r");
  if (!p) return e;
  std::array<char, 4096> buf{};
  for (std::size_t n; (n = fread(buf.data(), 1, buf.size(), p)) > 0;) e.output.append(buf.data(), n);
  const int status = pclose(p);
  if (WIFEXITED(status)) e.exit_code = WEXITSTATUS(status);
  if (WIFSIGNALED(status)) e.signal = WTERMSIG(status);
  return e;
}

sandbox::Scenario scenario_from(const std::string& yaml) {
  return sandbox::parse_scenario(yaml, "test.yaml");
}

}  // namespace carry::test
