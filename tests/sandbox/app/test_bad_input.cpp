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
  // Either remedy the message names holds the same team (each run in its own folder).
  CHECK(run_carry("run " + good + team + " --out '" + dir + "/rigid' --set simulation.attachment=rigid").exit_code == 0);
  CHECK(run_carry("run " + good + team + " --out '" + dir + "/iterations' --set simulation.velocity_iterations=16")
            .exit_code == 0);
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

TEST_CASE("sandbox: values given with --set that the engine or the loader refuses exit 2 naming --set", "[sandbox][cli][bad-input]") {
  // One per class of value: engine limits, law parameters, list paths, YAML syntax, counts.
  const std::string course = "'" + source_path("assets/courses/clutter.yaml") + "'";
  const std::vector<std::pair<std::string, std::string>> cases = {
      {"course.generators[0].count=5", "--set course.generators[0].count"},
      {"course.generators.99999999999999999999.count=1", "past the end"},
      {"course.generators.5.count=1", "the list has 1 elements"},
      {"controller.kk=1", "--set controller.kk"},
      {"avoidance.law=nope", "avoidance.law"},
      {"avoidance.gap.max_turn_deg=0", "avoidance.gap.max_turn_deg"},
      {"avoidance.gap.clearance=-1", "avoidance.gap.clearance"},
      {"avoidance.gap.lookahead=nan", "avoidance.gap.lookahead"},
      {"avoidance.vortex.tangential=-0.5", "avoidance.vortex.tangential"},
      {"avoidance.gap.return_gain=inf", "avoidance.gap.return_gain"},
      {"avoidance.gap.heading_hold=-0.1", "avoidance.gap.heading_hold"},
      {"avoidance.gap.heading_hold=inf", "avoidance.gap.heading_hold"},
      {"avoidance.gap.gain=1", "the avoidance law 'gap' takes clearance, lookahead, max_turn_deg, return_gain, heading_hold"},
      {"avoidance.gain=1", "give it in the law's block, avoidance.firas.gain"},
      {"avoidance={law: gap, lookahead: 4}", "avoidance.gap.lookahead"},
      {"avoidance.firas=3", "avoidance.firas: expected a map of keys"},
      {"controller.tangential=1", "the control law 'composite' takes k, k_i, gamma, lambda, theta0"},
      {"sensing.rays=0", "sensing.rays"},
      {"sensing.rays=100000", "sensing.rays"},
      {"sensing.range=-1", "sensing.range"},
      {"sensing.noise=nan", "sensing.noise"},
      {"simulation.seed=-1", "simulation.seed"},
      {"simulation.velocity_iterations=0", "simulation.velocity_iterations"},
      {"simulation.attachment=glue", "simulation.attachment"},
      {"floor.mu_f=-0.1", "floor.mu_f"},
      {"floor.g=0", "floor.g"},
      {"task.v_des=0", "task.v_des"},
      {"task.heading_deg=inf", "task.heading_deg"},
      {"task.goal.tolerance=0", "task.goal.tolerance"},
      {"controller.gamma=[1,2]", "controller.gamma"},
      {"controller.theta0=[0,0,0,.nan]", "controller.theta0"},
      {"controller.lambda=0", "controller.lambda"},
      {"robots={count: 0}", "robots.count"},
      {"robots={count: 1000000000}", "robots.count"},
      {"payload.inertia=0", "payload.inertia"},
      {"outputs.telemetry_interval=-1", "outputs.telemetry_interval"},
      {"=", "--set"},
      {"controller.k", "--set controller.k"},
      {"controller..k=1", "empty key"},
      {"controller.k=[1", "cannot parse"},
      {"course.generators.0.density=1e300", "density"},
      {"simulation.duration=9999999", "more than the 1e9"},
      {"simulation.duration=-1", "simulation.duration"},
      {"payload.size=[0,1]", "payload.size"},
      {"robots.radius=0", "robots.radius"},
      {"robots.mass=inf", "robots.mass"},
      {"outputs.telemetry=a/b.csv", "outputs.telemetry"},
      {"robots.velocity_sensor.noise=-1", "robots.velocity_sensor.noise"},
      {"robots.velocity_sensor.delay=1.5", "robots.velocity_sensor.delay"},
      {"robots.velocity_sensor.typo=1", "robots.velocity_sensor.typo"},
      {"robots.max_force=-0.1", "robots.max_force"},
      {"robots.failures=[{robots: [7], time: 1}]", "no robot 7"},
      {"robots.failures=[{robots: [0], time: 1}]", "no robot 0"},
      {"robots.failures=[{robots: [1, 1], time: 1}]", "listed twice"},
      {"robots.failures=[{robots: [1], time: 1}, {robots: [1], time: 2}]", "already fails"},
      {"robots.failures=[{robots: [1]}]", "missing required key 'time'"},
      {"robots.failures=[{count: 99, time: 1}]", "robots.failures[0].count"},
      {"robots.failures=[{time: 1}]", "give 'robots'"},
      {"robots.failures=[{robots: [1], time: 1, mode: constant}]", "needs 'force'"},
      {"robots.failures=[{robots: [1], time: 1, mode: explode}]", "robots.failures[0].mode"},
      {"robots.failures=[{robots: [1], time: 1, force: [1, 0]}]", "only applies to mode: constant"},
      {"robots.overrides=[{mass: 1}]", "needs 'robot'"},
      {"robots.overrides=[{robot: 1, controller: {control_dt: 0.1}}]", "control_dt"},
      {"robots.overrides=[{robot: 1}, {robot: 1}]", "already has an override"},
      {"floor.patches=[{type: wall, from: [0, 0], to: [1, 1]}]", "floor.patches[0].type"},
      {"floor.patches=[{type: box, center: [0, 0], size: [1, 1], mu_f: -1}]", "floor.patches[0].mu_f"},
      {"floor.support_grid=[2.5, 3]", "floor.support_grid"},
      {"task.speed_profile={kind: sine, amplitude: 2, period: 10}", "task.speed_profile.amplitude"},
      {"task.speed_profile={kind: sine, amplitude: 0.5}", "missing required key 'period'"},
      {"task.speed_profile={kind: piecewise, points: [[0, 0.1]]}", "drop v_des"},
      {"task.speed_profile={kind: wobble}", "task.speed_profile.kind"},
  };
  REQUIRE(cases.size() >= 40);
  for (const auto& [set, expected] : cases) {
    const auto r = run_carry("validate " + course + " --set '" + set + "'");
    INFO("--set " << set << " said: " << r.output);
    CHECK(r.signal == 0);
    CHECK(r.exit_code == 2);
    CHECK(r.output.find(expected) != std::string::npos);
  }
}

TEST_CASE("sandbox: an output folder holding another run is refused unless --force", "[sandbox][cli][bad-input]") {
  const std::string scenario = "'" + source_path("assets/scenarios/paper_n3.yaml") + "'";
  const std::string dir = temp_dir("another_run");
  const std::string run = "run " + scenario + " --out '" + dir + "' --set simulation.duration=1";
  REQUIRE(run_carry(run).exit_code == 0);
  CHECK(run_carry(run).exit_code == 0);  // the same run again replaces its own outputs
  const auto other = run_carry(run + " --set controller.k=0.3");
  INFO(other.output);
  CHECK(other.exit_code == 2);
  CHECK(other.output.find("holds the outputs of another run") != std::string::npos);
  CHECK(other.output.find("--force") != std::string::npos);
  CHECK(run_carry(run + " --set controller.k=0.3 --force").exit_code == 0);
  std::ifstream in(dir + "/summary.json");
  const auto j = nlohmann::json::parse(in);
  CHECK(j["overrides"].size() == 2);  // now the forced run's
}
