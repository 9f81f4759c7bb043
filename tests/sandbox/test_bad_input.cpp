// Malformed scenario files through the real carry executable: each gives exit
// code 2 and a message naming the file, the line and the key; none crashes.
// Each file under tests/data/bad_scenarios starts with
//   # expect: KEY-PATH LINE

#include <catch2/catch.hpp>
#include <nlohmann/json.hpp>
#include <filesystem>
#include <fstream>
#include <regex>

#include "test_support.h"

using carry::test::run_carry;
using carry::test::source_path;
using carry::test::temp_dir;

namespace {

struct Expectation {
  std::string key;
  int line = 0;
};

Expectation expectation(const std::string& path) {
  std::ifstream in(path);
  std::string first;
  std::getline(in, first);
  std::smatch m;
  Expectation e;
  if (std::regex_search(first, m, std::regex("# expect: (\\S+) (\\d+)"))) {
    e.key = m[1];
    e.line = std::stoi(m[2]);
  }
  return e;
}

std::vector<std::string> bad_files() {
  std::vector<std::string> files;
  for (const auto& f : std::filesystem::directory_iterator(source_path("tests/data/bad_scenarios")))
    if (f.path().extension() == ".yaml") files.push_back(f.path().string());
  std::sort(files.begin(), files.end());
  return files;
}

}  // namespace

TEST_CASE("sandbox: malformed scenarios are rejected with file, line and key", "[sandbox][cli][bad-input]") {
  const auto files = bad_files();
  REQUIRE(files.size() >= 15);
  const std::string out = temp_dir("bad_input");
  for (const auto& f : files) {
    const Expectation e = expectation(f);
    INFO(f);
    REQUIRE(!e.key.empty());
    for (const std::string cmd : {"validate", "run"}) {
      const auto r = run_carry(cmd + " '" + f + "'" + (cmd == "run" ? " --out '" + out + "'" : ""));
      INFO(cmd << " said: " << r.output);
      CHECK(r.signal == 0);
      CHECK(r.exit_code == 2);
      CHECK(r.output.find(f + ":" + std::to_string(e.line) + ":") != std::string::npos);
      CHECK(r.output.find(e.key) != std::string::npos);
      CHECK(r.output.rfind("error: ", 0) == 0);
    }
  }
  // Nothing was written for a rejected scenario.
  CHECK(std::filesystem::is_empty(out));
}

TEST_CASE("sandbox: the command line reports usage errors with exit code 2", "[sandbox][cli]") {
  const std::string good = "'" + source_path("assets/scenarios/paper_n6.yaml") + "'";
  CHECK(run_carry("--help").exit_code == 0);
  CHECK(run_carry("run --help").exit_code == 0);
  CHECK(run_carry("").exit_code == 2);
  const auto fly = run_carry("fly");
  CHECK(fly.exit_code == 2);
  CHECK(fly.output.find("unknown command 'fly'") != std::string::npos);
  CHECK(run_carry("run").exit_code == 2);
  CHECK(run_carry("run " + good + " --bogus").exit_code == 2);
  const auto missing = run_carry("validate /nonexistent/x.yaml");
  CHECK(missing.exit_code == 2);
  CHECK(missing.output.find("/nonexistent/x.yaml: cannot open") != std::string::npos);
  const auto set = run_carry("validate " + good + " --set simulation.dt=0");
  CHECK(set.exit_code == 2);
  CHECK(set.output.find("--set simulation.dt") != std::string::npos);
  CHECK(run_carry("validate " + good).exit_code == 0);
  const auto speed = run_carry("run " + good + " --speed -1");
  CHECK(speed.exit_code == 2);
  CHECK(speed.output.find("--speed: must be a number > 0, got -1") != std::string::npos);
  const std::string dir = temp_dir("cli_avi");
  const auto avi = run_carry("run " + good + " --out '" + dir + "' --video '" + dir + "/x.avi'");
  CHECK(avi.exit_code == 2);
  CHECK(avi.output.find("ending in .mp4") != std::string::npos);
  CHECK_FALSE(std::filesystem::exists(dir + "/telemetry.csv"));  // refused before running
}

TEST_CASE("sandbox: an unwritable output folder is a runtime failure, not a crash", "[sandbox][cli]") {
  const std::string good = "'" + source_path("assets/scenarios/paper_n6.yaml") + "'";
  const auto r = run_carry("run " + good + " --out /proc/carry_cannot_write --set simulation.duration=1");
  CHECK(r.signal == 0);
  CHECK(r.exit_code == 1);
  CHECK(r.output.find("error: ") != std::string::npos);
}

TEST_CASE("sandbox: welds that come apart stop the run with a clear error", "[sandbox][cli]") {
  // 200 welded robots on the paper's 1 kg payload are more than Box2D's solver holds
  // with 8 velocity iterations: the welds tear within a few dozen steps.
  const std::string good = "'" + source_path("assets/scenarios/paper_n3.yaml") + "'";
  const std::string team = " --set 'robots={count: 200, placement: even}' --set simulation.duration=2";
  const std::string dir = temp_dir("weld_failure");
  const auto torn = run_carry("run " + good + team + " --out '" + dir + "'");
  CHECK(torn.signal == 0);
  CHECK(torn.exit_code == 1);
  CHECK(torn.output.find("the welds came apart") != std::string::npos);
  CHECK(torn.output.find("simulation.attachment: rigid") != std::string::npos);
  const auto summary = nlohmann::json::parse(carry::test::read_text(dir + "/summary.json"));
  CHECK(summary.at("welds_failed") == true);
  CHECK(summary.at("completed") == false);
  // Either remedy the message names holds the same team.
  CHECK(run_carry("run " + good + team + " --out '" + dir + "' --set simulation.attachment=rigid").exit_code == 0);
  CHECK(run_carry("run " + good + team + " --out '" + dir + "' --set simulation.velocity_iterations=16").exit_code == 0);
}

TEST_CASE("sandbox: video counts that cannot be made exit 2 before anything runs", "[sandbox][cli][bad-input]") {
  const std::string good = "'" + source_path("assets/scenarios/paper_n6.yaml") + "'";
  const std::string dir = temp_dir("bad_video");
  for (const std::string option : {"--speed 1e-9", "--fps nan", "--speed inf"}) {
    const auto r = run_carry("run " + good + " --out '" + dir + "' --video '" + dir + "/v.mp4' " + option);
    INFO(option << " said: " << r.output);
    CHECK(r.signal == 0);
    CHECK(r.exit_code == 2);
    CHECK(!std::filesystem::exists(dir + "/v.mp4"));
  }
}

TEST_CASE("sandbox: input files must be one regular YAML document, outputs distinct files", "[sandbox][cli][bad-input]") {
  const std::string dir = temp_dir("bad_files");
  std::ofstream(dir + "/multi.yaml") << "payload: {mass: 1.0}\n---\npayload: {mass: 2.0}\n";
  for (const std::string& path : {dir + "/multi.yaml", std::string("/dev/zero"), dir}) {
    const auto r = run_carry("validate '" + path + "'");
    INFO(path << " said: " << r.output);
    CHECK(r.signal == 0);
    CHECK(r.exit_code == 2);
    CHECK(r.output.find(path) != std::string::npos);
  }
  const std::string good = "'" + source_path("assets/scenarios/paper_n6.yaml") + "'";
  const auto r = run_carry("run " + good + " --set outputs.summary=v.mp4 --out '" + dir + "' --video '" + dir + "/v.mp4'");
  INFO(r.output);
  CHECK(r.exit_code == 2);
  CHECK(r.output.find("is also the run's v.mp4") != std::string::npos);
}
