// Plans on the shipped cluttered maps: collision-free when checked densely with
// the footprint, the same for the same seed; clear errors for impossible tasks;
// and the closed loop: the team follows the goal lines from its own odometry.

#include <catch2/catch.hpp>
#include <csignal>
#include <filesystem>
#include <nlohmann/json.hpp>
#include <chrono>
#include <cmath>
#include <regex>

#include "planning/footprint_checker.h"
#include "planning/planner.h"
#include "sandbox/run/route.h"
#include "sandbox/run/run.h"
#include "sandbox/model/scenario_loader.h"
#include "test_support.h"

using namespace carry;
using carry::test::read_text;
using carry::test::run_carry;
using carry::test::source_path;
using carry::test::temp_dir;

namespace {


std::string polyline_of(const std::string& json) {
  return nlohmann::json::parse(json).at("polyline").dump();
}

}  // namespace

TEST_CASE("planning: plans are collision-free when checked densely with the footprint", "[planning]") {
  const std::string map = GENERATE(as<std::string>{}, "planned_clutter", "planned_gap");
  const sandbox::Scenario sc = sandbox::load_scenario(source_path("assets/courses/" + map + ".yaml"));
  const planning::Plan plan = sandbox::plan_route(sc);
  REQUIRE(plan.polyline.size() >= 2);
  CHECK(plan.segments.size() + 1 == plan.polyline.size());
  // The footprint grown by the planner's clearance, every centimetre along the path.
  const planning::PlanningProblem problem = sandbox::planning_problem(sc);
  const planning::FootprintChecker checker(problem);
  for (std::size_t i = 0; i + 1 < plan.polyline.size(); ++i)
    CHECK(checker.motion_valid(plan.polyline[i], plan.polyline[i + 1], 0.01));
  CHECK((plan.polyline.front() - problem.start).norm() < 1e-9);
  CHECK((plan.polyline.back() - problem.goal).norm() < 1e-3);
  // The checker itself is not blind: the straight line to the goal is blocked on both maps.
  CHECK_FALSE(checker.motion_valid(problem.start, problem.goal, 0.01));
  double length = 0;
  for (const auto& s : plan.segments) {
    length += s.length;
    CHECK(std::abs(s.heading.norm() - 1.0) < 1e-12);
  }
  CHECK(std::abs(length - plan.length) < 1e-9);
}

TEST_CASE("planning: the same seed gives the same plan", "[planning]") {
  const std::string map = GENERATE(as<std::string>{}, "planned_clutter", "planned_gap");
  const std::string file = "'" + source_path("assets/courses/" + map + ".yaml") + "'";
  const std::string a = temp_dir("plan_a"), b = temp_dir("plan_b"), c = temp_dir("plan_c");
  REQUIRE(run_carry("plan " + file + " --out " + a).exit_code == 0);
  REQUIRE(run_carry("plan " + file + " --out " + b).exit_code == 0);
  REQUIRE(run_carry("plan " + file + " --out " + c + " --set simulation.seed=77").exit_code == 0);
  const std::string pa = polyline_of(read_text(a + "/plan.json")), pb = polyline_of(read_text(b + "/plan.json"));
  REQUIRE(!pa.empty());
  CHECK(pa == pb);
  CHECK(pa != polyline_of(read_text(c + "/plan.json")));  // and the seed matters
  CHECK(read_text(a + "/plan.png").size() > 1000);
}

TEST_CASE("planning: impossible tasks end with a clear error and a non-zero exit", "[planning][cli]") {
  const auto unreachable = run_carry("plan '" + source_path("tests/data/planning/unreachable.yaml") + "'");
  CHECK(unreachable.exit_code == 1);
  CHECK(unreachable.output.find("no collision-free path") != std::string::npos);
  CHECK(unreachable.output.find("approximate path is never followed") != std::string::npos);
  const auto start = run_carry("run '" + source_path("tests/data/planning/start_in_collision.yaml") + "' --out " +
                               temp_dir("plan_start"));
  CHECK(start.exit_code == 2);
  CHECK(start.output.find("the start (") != std::string::npos);
  CHECK(start.output.find("in collision") != std::string::npos);
  const auto off = run_carry("plan '" + source_path("tests/data/planning/goal_off_map.yaml") + "'");
  CHECK(off.exit_code == 2);
  CHECK(off.output.find("off the map") != std::string::npos);
  const auto bad = run_carry("validate '" + source_path("assets/courses/planned_gap.yaml") + "' --set planner.kind=astar");
  CHECK(bad.exit_code == 2);
  CHECK(bad.output.find("planner.kind") != std::string::npos);
}

TEST_CASE("planning: the team follows the goal lines to the goal without contacts", "[planning][slow]") {
  const std::string map = GENERATE(as<std::string>{}, "planned_clutter", "planned_gap");
  const sandbox::Scenario sc = sandbox::load_scenario(source_path("assets/courses/" + map + ".yaml"));
  REQUIRE(sc.avoidance.enabled);  // with the repulsive term on
  sandbox::RunOptions o;
  o.out_dir = temp_dir("plan_loop");
  o.progress = false;
  const sandbox::RunResult r = sandbox::run_scenario(sc, o);
  const sandbox::Summary& s = r.summary;
  INFO(r.summary_json);
  REQUIRE(s.goal);
  CHECK(s.goal->time.has_value());
  CHECK(s.obstacles.contacts == 0);
  // The summary reports the largest distance of the centre of mass from the polyline,
  // and the bound it must stay under: the clearance the plan keeps all round.
  REQUIRE(s.route);
  CHECK(s.route->deviation_bound == sc.planner.clearance);
  CHECK(s.route->max_deviation > 0.0);
  CHECK(s.route->max_deviation < s.route->deviation_bound);
  // Every robot turned onto every goal line from its own odometry (the run ends on
  // entering the goal region, on the last line).
  REQUIRE(r.plan);
  CHECK(static_cast<std::size_t>(s.route->segments_done_min) + 1 >= r.plan->segments.size());
}

TEST_CASE("planning: every offered planner plans without crashing", "[planning][cli]") {
  const std::string file = "'" + source_path("assets/courses/planned_gap.yaml") + "'";
  for (const auto& name : planning::planner_names()) {
    const auto r = run_carry("plan " + file + " --out " + temp_dir("planners") + " --set planner.kind=" + name +
                             " --set planner.time=0.5");
    INFO(name << ": " << r.output);
    CHECK(r.signal == 0);
    CHECK(r.exit_code == 0);
  }
}

TEST_CASE("planning: a signal stops the planner at once in carry plan and carry run", "[planning][cli][signal]") {
  for (const std::string cmd : {"plan", "run"}) {
    const std::string dir = temp_dir("plan_signal_" + cmd);
    // An optimizing planner uses its whole budget: 60 s, unless the signal stops it.
    const int pid = carry::test::spawn_carry({cmd, source_path("assets/courses/planned_gap.yaml"), "--set",
                                              "planner.kind=rrtstar", "--set", "planner.time=60", "--out", dir},
                                             dir + "/../" + cmd + "_log.txt");
    REQUIRE(pid > 0);
    // Signalled once its handler is in place (before that a signal kills it outright).
    REQUIRE(carry::test::wait_until([&] { return carry::test::catches_signal(pid, SIGINT); }));
    const auto t0 = std::chrono::steady_clock::now();
    kill(pid, SIGINT);
    const auto e = carry::test::wait_carry(pid);
    const double waited = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
    INFO(cmd << ": " << read_text(dir + "/../" + cmd + "_log.txt"));
    CHECK(e.exit_code == 128 + SIGINT);
    CHECK(waited < 30.0);  // far below the 60 s budget it would otherwise use
    CHECK(!std::filesystem::exists(dir + "/summary.json"));
    CHECK(!std::filesystem::exists(dir + "/plan.json"));
  }
}
