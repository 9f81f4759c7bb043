// The parameters every law declares: the docs hold exactly the declared tables, every key of
// every law survives a save and a load at a value off its default, and the window's live
// values come from the same tables.

#include <catch2/catch.hpp>

#include "agents/avoidance_law.h"
#include "agents/control_law.h"
#include "agents/safety_filter.h"
#include "sandbox/app/live_values.h"
#include "sandbox/model/law_docs.h"
#include "sandbox/model/scenario_loader.h"
#include "sandbox/model/scenario_writer.h"
#include "test_support.h"

using namespace carry::sandbox;
using carry::agents::Params;
using carry::agents::ParamTable;
using carry::test::source_path;

namespace {

// Every key moved off its default within its range, each by a different factor, so that
// a writer or loader that swaps two keys fails too.
Params off_defaults(const ParamTable& table) {
  Params p(table);
  double factor = 1.25;
  for (const auto& spec : table) {
    std::vector<double> v = spec.value;
    for (std::size_t i = 0; i < v.size(); ++i) {
      const double up = v[i] == 0.0 ? 0.1 * factor + 0.01 * i : factor * v[i] + 0.001 * i;
      v[i] = spec.range.contains(up) ? up : v[i] / factor;
    }
    p.set(spec.key, v);
    factor += 0.25;
  }
  return p;
}

}  // namespace

TEST_CASE("sandbox: docs/scenarios.md holds the law tables the laws declare", "[sandbox][scenario][laws]") {
  const std::string doc = carry::test::read_text(source_path("docs/scenarios.md"));
  const std::string begin = "<!-- law tables: begin (carry laws) -->\n", end = "<!-- law tables: end -->";
  const auto a = doc.find(begin), b = doc.find(end);
  REQUIRE(a != std::string::npos);
  REQUIRE(b != std::string::npos);
  // What the program prints (this test binary registers a sensor of its own, test_sensors.cpp).
  const carry::test::Exec laws = carry::test::run_carry("laws");
  REQUIRE(laws.exit_code == 0);
  // On a difference: regenerate the section from `carry laws`.
  CHECK(doc.substr(a + begin.size(), b - a - begin.size()) == laws.output);
  CHECK(laws.output.find("Control law `controller.kind`: composite, peb, pi, teb") != std::string::npos);
  for (const auto& name : carry::agents::avoidance_law_names())
    if (name.rfind("test_", 0) != 0) CHECK(laws.output.find("`avoidance.law: " + name + "`") != std::string::npos);
}

TEST_CASE("sandbox: every key of every law round-trips through save and load", "[sandbox][scenario][laws]") {
  const Scenario base = load_scenario(source_path("assets/courses/clutter.yaml"));
  const std::string dir = carry::test::temp_dir("law_round_trip");
  for (const auto& control : carry::agents::control_law_names())
    for (const auto& avoidance : carry::agents::avoidance_law_names()) {
      INFO("control law " << control << ", avoidance law " << avoidance);
      Scenario s = base;
      s.controller.gains.law = control;
      s.controller.gains.params = off_defaults(carry::agents::control_law_table(control));
      s.avoidance.law = avoidance;
      for (const auto& name : carry::agents::avoidance_law_names())
        s.avoidance.laws[name] = off_defaults(carry::agents::avoidance_law_table(name));
      s.avoidance.safety = off_defaults(carry::agents::safety_filter_table());
      s.avoidance.safety.set("enabled", 1.0);  // a Boolean: true, not a factor off
      s.sensing.sensor.range = std::max(s.sensing.sensor.range, avoidance_reach(s));
      save_scenario(s, dir + "/saved.yaml");
      const Scenario back = load_scenario(dir + "/saved.yaml");
      CHECK(back.controller.gains.law == control);
      CHECK(back.avoidance.law == avoidance);
      for (const auto& [key, v] : s.controller.gains.params.entries()) {
        INFO("controller." << key);
        CHECK(back.controller.gains.params.values(key) == v);
      }
      for (const auto& [name, params] : s.avoidance.laws)
        for (const auto& [key, v] : params.entries()) {
          INFO("avoidance." << name << "." << key);
          REQUIRE(back.avoidance.laws.count(name));
          CHECK(back.avoidance.laws.at(name).values(key) == v);
        }
      for (const auto& [key, v] : s.avoidance.safety.entries()) {
        INFO("avoidance.safety." << key);
        CHECK(back.avoidance.safety.values(key) == v);
      }
    }
}

TEST_CASE("sandbox: the window's live values are the chosen laws' declared parameters", "[sandbox][viewer][laws]") {
  Scenario s = load_scenario(source_path("assets/courses/gap_compass.yaml"));
  std::vector<std::string> names;
  for (const auto& lv : live_values(s)) names.push_back(lv.name);
  for (const char* key : {"v_des", "mu_f", "mu_v", "k", "k_i", "gamma", "lambda", "clearance", "lookahead",
                          "max_turn_deg", "return_gain", "heading_hold"})
    CHECK(std::find(names.begin(), names.end(), key) != names.end());
  CHECK(std::find(names.begin(), names.end(), "theta0") == names.end());  // an initial value
  CHECK(std::find(names.begin(), names.end(), "gain") == names.end());    // firas's, not the gap law's
  CHECK(set_live_value(s, "heading_hold=0.45") == "");
  CHECK(s.avoidance.laws.at("gap").number("heading_hold") == 0.45);
  CHECK(set_live_value(s, "avoidance.gap.lookahead=5") == "");  // the full path works too
  CHECK(s.avoidance.laws.at("gap").number("lookahead") == 5.0);
  CHECK_THAT(set_live_value(s, "max_turn_deg=90"), Catch::Matchers::Contains("must be in (0, 90)"));
  // FIRAS's influence is a distance the sensor must reach: setting it widens the range.
  Scenario f = load_scenario(source_path("assets/courses/fig9.yaml"));
  REQUIRE(f.avoidance.law == "firas");
  REQUIRE(f.sensing.sensor.range == 2.0);
  CHECK(set_live_value(f, "influence=2.5") == "");
  CHECK(f.sensing.sensor.range == 2.5);
}

TEST_CASE("laws: a key's unit is the one its law or sensor table declares", "[laws][units]") {
  using carry::sandbox::key_unit;
  CHECK(key_unit("controller.k") == carry::agents::control_law_table("composite").front().unit);
  CHECK(key_unit("controller.k") == "N s/m");
  CHECK(key_unit("avoidance.gap.lookahead") == "m");
  CHECK(key_unit("avoidance.firas.influence") == "m");
  CHECK(key_unit("sensing.range") == "m");
  CHECK(key_unit("sensing.rays").empty());          // a count
  CHECK(key_unit("sensing.rate") == "Hz");
  CHECK(key_unit("sensing.fov_deg") == "deg");
  CHECK(key_unit("sensing.heading.drift_deg") == "deg/sqrt(s)");
  CHECK(key_unit("avoidance.nolaw.gain").empty());  // no such law: no unit, no throw
  CHECK(key_unit("robots.count").empty());
  CHECK(key_unit("controller.nokey").empty());
}

TEST_CASE("sandbox: the gap law's defer without its compass hold is refused where it is written", "[sandbox][scenario][laws]") {
  const std::string course = source_path("assets/courses/clutter.yaml");
  CHECK_THROWS_WITH(load_scenario(course, {"avoidance.gap.defer=0.8", "avoidance.gap.heading_hold=0"}),
                    Catch::Matchers::Contains("clutter.yaml:") && Catch::Matchers::Contains("defer needs heading_hold > 0"));
  CHECK_NOTHROW(load_scenario(course, {"avoidance.gap.defer=0.8"}));
}

TEST_CASE("sandbox: the safety filter's speed limit without a brake is refused where it is written",
          "[sandbox][scenario][laws]") {
  const std::string course = source_path("assets/courses/wall.yaml");  // its filter has no brake
  CHECK_THROWS_WITH(load_scenario(course, {"avoidance.safety.speed_limit=2"}),
                    Catch::Matchers::Contains("avoidance.safety") && Catch::Matchers::Contains("speed_limit needs brake"));
  CHECK_NOTHROW(load_scenario(course, {"avoidance.safety.speed_limit=2", "avoidance.safety.brake=5"}));
}
