#include "test_support.h"

#include <fcntl.h>
#include <spawn.h>
#include <sys/wait.h>
#include <unistd.h>

#include <array>
#include <chrono>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <thread>

#include "sandbox/model/scenario_loader.h"
#include "sandbox/run/step_loop.h"

extern char** environ;

namespace carry::test {

namespace {

class EachStep : public sandbox::StepObserver {
 public:
  explicit EachStep(const std::function<void(const sandbox::Simulation&)>& f) : f_(f) {}
  void step(const sandbox::Simulation& sim) override {
    if (f_) f_(sim);
  }

 private:
  const std::function<void(const sandbox::Simulation&)>& f_;
};

}  // namespace

sandbox::RunInfo run_loop(sandbox::Simulation& sim, const std::function<void(const sandbox::Simulation&)>& each) {
  sandbox::StepLoop loop(sim);
  EachStep observer(each);
  loop.add(observer);
  return loop.run();
}

std::string source_path(const std::string& relative) {
  return std::string(CARRY_SOURCE_DIR) + "/" + relative;
}

namespace {
// Removes this process's temporary folders when it exits.
struct TempDirs {
  std::vector<std::filesystem::path> paths;
  ~TempDirs() {
    std::error_code ec;
    for (const auto& p : paths) std::filesystem::remove_all(p, ec);
  }
};
TempDirs& temp_dirs() {
  static TempDirs dirs;
  return dirs;
}
}  // namespace

std::string temp_dir(const std::string& name) {
  namespace fs = std::filesystem;
  // The pid keeps test cases that ctest runs in parallel out of each other's way.
  const fs::path p = fs::temp_directory_path() / ("carry_test_" + name + "_" + std::to_string(getpid()));
  fs::remove_all(p);
  fs::create_directories(p);
  temp_dirs().paths.push_back(p);
  return p.string();
}

std::string read_text(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  std::stringstream s;
  s << in.rdbuf();
  return s.str();
}

std::string carry_exe() { return CARRY_EXE; }

Exec run_carry(const std::string& args) { return run_program(CARRY_EXE, args); }

Exec run_program(const std::string& exe, const std::string& args) {
  Exec e;
  const std::string cmd = "'" + exe + "' " + args + " 2>&1";
  FILE* p = popen(cmd.c_str(), "r");
  if (!p) return e;
  std::array<char, 4096> buf{};
  for (std::size_t n; (n = fread(buf.data(), 1, buf.size(), p)) > 0;) e.output.append(buf.data(), n);
  const int status = pclose(p);
  if (WIFEXITED(status)) e.exit_code = WEXITSTATUS(status);
  if (WIFSIGNALED(status)) e.signal = WTERMSIG(status);
  return e;
}

int spawn_carry(const std::vector<std::string>& args, const std::string& log) {
  std::vector<std::string> all = {CARRY_EXE};
  all.insert(all.end(), args.begin(), args.end());
  std::vector<char*> argv;
  for (auto& a : all) argv.push_back(a.data());
  argv.push_back(nullptr);
  posix_spawn_file_actions_t fa;
  posix_spawn_file_actions_init(&fa);
  posix_spawn_file_actions_addopen(&fa, STDOUT_FILENO, log.c_str(), O_WRONLY | O_CREAT | O_TRUNC, 0644);
  posix_spawn_file_actions_adddup2(&fa, STDOUT_FILENO, STDERR_FILENO);
  pid_t pid = -1;
  if (posix_spawn(&pid, CARRY_EXE, &fa, nullptr, argv.data(), environ) != 0) pid = -1;
  posix_spawn_file_actions_destroy(&fa);
  return pid;
}

bool wait_until(const std::function<bool()>& holds, double seconds) {
  const auto end = std::chrono::steady_clock::now() + std::chrono::duration<double>(seconds);
  while (std::chrono::steady_clock::now() < end) {
    if (holds()) return true;
    std::this_thread::sleep_for(std::chrono::milliseconds(20));
  }
  return holds();
}

bool catches_signal(int pid, int sig) {
  // SigCgt in /proc/PID/status: the mask of the signals it has handlers for, in hex.
  std::ifstream in("/proc/" + std::to_string(pid) + "/status");
  std::string line;
  while (std::getline(in, line))
    if (line.rfind("SigCgt:", 0) == 0) return (std::stoull(line.substr(7), nullptr, 16) >> (sig - 1)) & 1u;
  return false;
}

Exec wait_carry(int pid) {
  Exec e;
  int status = 0;
  if (waitpid(pid, &status, 0) != pid) return e;
  if (WIFEXITED(status)) e.exit_code = WEXITSTATUS(status);
  if (WIFSIGNALED(status)) e.signal = WTERMSIG(status);
  return e;
}

std::string shell(const std::string& command) {
  std::string out;
  FILE* p = popen((command + " 2>&1").c_str(), "r");
  if (!p) return out;
  std::array<char, 4096> buf{};
  for (std::size_t n; (n = fread(buf.data(), 1, buf.size(), p)) > 0;) out.append(buf.data(), n);
  pclose(p);
  return out;
}

sandbox::Scenario scenario_from(const std::string& yaml) {
  return sandbox::parse_scenario(yaml, "test.yaml");
}

}  // namespace carry::test
