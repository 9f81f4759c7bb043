// Scenario files: the shipped paper files hold the paper's values, overrides
// apply, and errors name file, line, column and key.

#include <catch2/catch.hpp>
#include <cmath>
#include <filesystem>

#include "sandbox/app/live_values.h"
#include "sandbox/model/input_error.h"
#include "sandbox/model/perimeter.h"
#include "sandbox/model/scenario_loader.h"
#include "sandbox/model/scenario_writer.h"
#include "test_support.h"

using namespace carry::sandbox;
using carry::test::source_path;
using Catch::Matchers::Contains;
using Catch::Matchers::WithinAbs;

TEST_CASE("sandbox: the paper scenarios hold the Section V parameters", "[sandbox][scenario]") {
  const std::string name = GENERATE("paper_n3", "paper_n6");
  const Scenario s = load_scenario(source_path("assets/scenarios/" + name + ".yaml"));
  CHECK(s.payload.mass == 1.0);
  CHECK(s.payload.inertia == 0.4);
  CHECK(s.robots.mass == 0.05);
  CHECK(s.robots.attach.size() == (name == "paper_n3" ? 3u : 6u));
  for (const auto& a : s.robots.attach) CHECK(distance_to_perimeter(s.payload.size, a) < 1e-3);
  CHECK(s.controller.gains.params.number("k") == 0.2);
  CHECK(s.controller.gains.params.number("k_i") == 0.01);
  CHECK(s.controller.gains.params.vec4("gamma") == Eigen::Vector4d::Constant(0.6));
  CHECK(s.controller.gains.law == "composite");
  CHECK(s.task.v_des == 0.1);
  CHECK_THAT(s.task.heading, WithinAbs(M_PI / 6, 1e-12));
  CHECK(s.floor.mu_f == 0.1);
  CHECK(s.floor.mu_v == 0.3);
  CHECK(s.floor.coulomb_moment_arm == 0.0);  // the paper's mode
  // The rectangle's own inertia matches I_o = m (w^2 + h^2) / 12 within 0.1 %.
  const double rect = s.payload.mass * s.payload.size.squaredNorm() / 12.0;
  CHECK(std::abs(rect - s.payload.inertia) < 1e-3 * s.payload.inertia);
}

TEST_CASE("sandbox: --set overrides any value and errors name the option", "[sandbox][scenario]") {
  const std::string file = source_path("assets/scenarios/paper_n6.yaml");
  const Scenario s = load_scenario(file, {"controller.k=0.35", "task.heading_deg=45",
                                          "simulation.attachment=rigid", "floor={mu_f: 0.2}"});
  CHECK(s.controller.gains.params.number("k") == 0.35);
  CHECK_THAT(s.task.heading, WithinAbs(M_PI / 4, 1e-12));
  CHECK(s.simulation.attachment == Attachment::Rigid);
  CHECK(s.floor.mu_f == 0.2);
  CHECK(s.floor.mu_v == 0.3);  // a replaced section takes defaults for the rest
  CHECK_THROWS_WITH(load_scenario(file, {"payload.mass=-2"}), Contains("--set payload.mass") && Contains("must be in [0.0001, 1e+06], got -2"));
  CHECK_THROWS_WITH(load_scenario(file, {"payload.colour=red"}), Contains("--set payload.colour") && Contains("unknown key"));
  CHECK_THROWS_WITH(load_scenario(file, {"controller.k"}), Contains("key.path=value"));
  CHECK_THROWS_WITH(load_scenario(file, {"controller..k=1"}), Contains("empty key"));
  CHECK_THROWS_WITH(load_scenario(file, {"task.v_des.x=1"}), Contains("not a map"));
}

TEST_CASE("sandbox: a count with a placement rule places robots on the perimeter", "[sandbox][scenario]") {
  const Scenario even = parse_scenario("robots: {count: 5, placement: even}\n", "t.yaml");
  REQUIRE(even.robots.attach.size() == 5);
  CHECK(even.robots.placement == Placement::Even);
  const Scenario r1 = parse_scenario("robots: {count: 5, placement: random}\nsimulation: {seed: 9}\n", "t.yaml");
  const Scenario r2 = parse_scenario("robots: {count: 5, placement: random}\nsimulation: {seed: 9}\n", "t.yaml");
  const Scenario r3 = parse_scenario("robots: {count: 5, placement: random}\nsimulation: {seed: 10}\n", "t.yaml");
  CHECK(r1.robots.attach == r2.robots.attach);
  CHECK(r1.robots.attach != r3.robots.attach);
  for (const auto& a : r1.robots.attach) CHECK(distance_to_perimeter(r1.payload.size, a) < 1e-12);
}

TEST_CASE("sandbox: a course file of its own is read, and its errors name it", "[sandbox][scenario][course]") {
  CHECK_THROWS_WITH(load_scenario(source_path("tests/data/courses/includes_bad.yaml")),
                    Contains("tests/data/courses/bad_included.yaml:4:") && Contains("obstacles[1].spin"));
  const Scenario fig9 = load_scenario(source_path("assets/courses/fig9.yaml"));
  CHECK(fig9.course.obstacles.size() == 3);
  CHECK(fig9.avoidance.enabled);
  CHECK(fig9.sensing.enabled);
  CHECK(fig9.task.goal.enabled);
}

TEST_CASE("sandbox: errors carry 1-based line and column", "[sandbox][scenario]") {
  const std::string text = "payload:\n  size: [2.0, 1.0]\n  mass: -3\n";
  CHECK_THROWS_WITH(parse_scenario(text, "x.yaml"), Contains("x.yaml:3:9: payload.mass: must be in [0.0001, 1e+06], got -3"));
  CHECK_THROWS_AS(parse_scenario("", "x.yaml"), InputError);
  CHECK_THROWS_AS(parse_scenario("- 1\n- 2\n", "x.yaml"), InputError);
}

TEST_CASE("sandbox: a saved scenario reads back to the same scenario", "[sandbox][scenario]") {
  const std::string name = GENERATE("scenarios/paper_n3", "courses/clutter", "courses/planned_gap");
  const Scenario a = load_scenario(source_path("assets/" + name + ".yaml"));
  const std::string path = carry::test::temp_dir("saved") + "/saved.yaml";
  save_scenario(a, path);
  const Scenario b = load_scenario(path);
  CHECK(b.name == a.name);
  CHECK(b.payload.size == a.payload.size);
  CHECK(b.robots.attach == a.robots.attach);
  CHECK(b.controller.gains.params.vec4("gamma") == a.controller.gains.params.vec4("gamma"));
  CHECK(b.controller.gains.law == a.controller.gains.law);
  CHECK(b.task.heading == a.task.heading);
  CHECK(b.task.goal.position == a.task.goal.position);
  REQUIRE(b.course.obstacles.size() == a.course.obstacles.size());
  for (std::size_t i = 0; i < a.course.obstacles.size(); ++i) {
    CHECK(b.course.obstacles[i].shape == a.course.obstacles[i].shape);
    CHECK(b.course.obstacles[i].center == a.course.obstacles[i].center);
    CHECK(b.course.obstacles[i].size == a.course.obstacles[i].size);
    CHECK(b.course.obstacles[i].angle == a.course.obstacles[i].angle);
    CHECK(b.course.obstacles[i].points == a.course.obstacles[i].points);
  }
  CHECK(b.avoidance.law == a.avoidance.law);
  for (const auto& [law, params] : a.avoidance.laws) {  // every block the file gives, key by key
    REQUIRE(b.avoidance.laws.count(law));
    for (const auto& key : carry::agents::avoidance_law_table(law))
      if (params.has(key.key)) CHECK(b.avoidance.laws.at(law).values(key.key) == params.values(key.key));
  }
  CHECK(b.sensing.sensor.occlusion == a.sensing.sensor.occlusion);
  CHECK(b.sensing.sensor.rate == a.sensing.sensor.rate);
  CHECK(b.planner.enabled == a.planner.enabled);
  CHECK(b.planner.config.bounds_max == a.planner.config.bounds_max);
  CHECK(b.simulation.seed == a.simulation.seed);
}

TEST_CASE("sandbox: the window's typed values are checked like the file's and set exactly", "[sandbox][viewer]") {
  carry::sandbox::Scenario s = load_scenario(source_path("assets/scenarios/paper_n6.yaml"));
  using carry::sandbox::set_live_value;
  CHECK(set_live_value(s, "k=0.35") == "");
  CHECK(s.controller.gains.params.number("k") == 0.35);
  CHECK(set_live_value(s, "gamma=0.25") == "");
  CHECK(s.controller.gains.params.vec4("gamma") == Eigen::Vector4d::Constant(0.25));
  CHECK(set_live_value(s, "v_des=0.123456789") == "");
  CHECK(s.task.v_des == 0.123456789);  // exactly, not a slider's 1-in-100 step
  CHECK(set_live_value(s, "influence=2.5") == "");
  CHECK(s.sensing.sensor.range >= 2.5);
  const carry::sandbox::Scenario before = s;
  CHECK_THAT(set_live_value(s, "k=0"), Catch::Matchers::Contains("must be > 0"));
  CHECK_THAT(set_live_value(s, "mu_f=-1"), Catch::Matchers::Contains("must be >= 0"));
  CHECK_THAT(set_live_value(s, "k=abc"), Catch::Matchers::Contains("not a finite number"));
  CHECK_THAT(set_live_value(s, "k=inf"), Catch::Matchers::Contains("not a finite number"));
  CHECK_THAT(set_live_value(s, "mass=2"), Catch::Matchers::Contains("no live value 'mass'"));
  CHECK_THAT(set_live_value(s, "k"), Catch::Matchers::Contains("not NAME=NUMBER"));
  CHECK(s.controller.gains.params.number("k") == before.controller.gains.params.number("k"));
  CHECK(set_live_value(s, "mu_f=0") == "");  // zero is a floor without Coulomb friction
}

TEST_CASE("sandbox: every shipped scenario and course loads, and saving it is a fixed point", "[sandbox][scenario]") {
  namespace fs = std::filesystem;
  int files = 0;
  for (const char* dir : {"assets/scenarios", "assets/courses"})
    for (const auto& e : fs::directory_iterator(source_path(dir))) {
      if (e.path().extension() != ".yaml") continue;
      INFO(e.path());
      const Scenario a = load_scenario(e.path().string());
      const std::string text = scenario_yaml(a);
      const Scenario b = parse_scenario(text, e.path().string());
      CHECK(scenario_yaml(b) == text);
      ++files;
    }
  CHECK(files >= 17);
}

TEST_CASE("sandbox: the realistic sensor's keys are saved and read back", "[sandbox][scenario][sensors]") {
  const Scenario a = load_scenario(source_path("assets/courses/clutter.yaml"),
                                   {"sensing.rate=20", "sensing.occlusion=true", "sensing.fov_deg=270",
                                    "sensing.heading={noise_deg: 1, bias_deg: 2, drift_deg: 0.1}",
                                    "avoidance.grasp_error=0.05"});
  const std::string path = carry::test::temp_dir("saved_sensors") + "/saved.yaml";
  save_scenario(a, path);
  const Scenario b = load_scenario(path);
  CHECK(b.sensing.sensor.rate == 20.0);
  CHECK(b.sensing.sensor.occlusion);
  CHECK(b.sensing.sensor.fov_deg == 270.0);
  CHECK(b.sensing.block("heading").number("noise_deg") == 1.0);
  CHECK(b.sensing.block("heading").number("bias_deg") == 2.0);
  CHECK(b.sensing.block("heading").number("drift_deg") == 0.1);
  CHECK(b.avoidance.grasp_error == 0.05);
}
