// A team of plain agents stepped as one batch (agents/agent_batch.h) against the same team
// stepped agent by agent: the same motion, forces and estimates, bit for bit, for the
// shipped scenarios that have plain agents, welded and rigid; and which teams are batched.

#include <catch2/catch.hpp>

#include "agents/composite_law.h"
#include "sandbox/model/scenario_loader.h"
#include "sandbox/simulation/sensor.h"
#include "sandbox/simulation/simulation.h"
#include "sandbox/simulation/world.h"
#include "test_support.h"

using namespace carry::sandbox;
using carry::test::source_path;

namespace {

using carry::agents::CompositeLaw;

// The composite law behind a wrapper: the same arithmetic, but not a law the batch takes,
// so a team running it is stepped agent by agent.
class OneByOne : public carry::agents::ControlLaw {
 public:
  explicit OneByOne(const carry::agents::Params& p) : law_(carry::agents::Adaptation::Composite, p) {}
  std::unique_ptr<ControlLaw> clone() const override { return std::make_unique<OneByOne>(*this); }
  Eigen::Vector2d act(const carry::agents::Measurement& m, const Eigen::Vector2d& target, bool hold) override {
    return law_.act(m, target, hold);
  }
  void corner(carry::agents::CornerIntegral r, const Eigen::Matrix2d& turn, const Eigen::Vector2d& target) override {
    law_.corner(r, turn, target);
  }
  void set_params(const carry::agents::Params& p) override { law_.set_params(p); }
  Eigen::Vector4d estimates() const override { return law_.estimates(); }
  Eigen::Vector2d error_integral() const override { return law_.error_integral(); }
  Eigen::Vector4d estimate_rate() const override { return law_.estimate_rate(); }
  double prediction_error() const override { return law_.prediction_error(); }

 private:
  CompositeLaw law_;
};

const carry::agents::ControlLawRegistrar one_by_one("composite_one_by_one", carry::agents::composite_law_table(),
                                                    [](const carry::agents::Params& p) {
                                                      return std::make_unique<OneByOne>(p);
                                                    });

// While it lives, the registry holds the built-in sensors alone (this binary registers a
// test sensor), so that a batch reads the velocity sensors alone.
struct BuiltinSensorsOnly {
  BuiltinSensorsOnly() {
    const auto names = sensor_names();
    for (std::size_t i = 3; i < names.size(); ++i) removed.emplace_back(names[i], unregister_sensor(names[i]));
  }
  ~BuiltinSensorsOnly() {
    for (auto& [name, factory] : removed) register_sensor(name, factory);
  }
  std::vector<std::pair<std::string, SensorFactory>> removed;
};

void compare_once(const Scenario& sc, bool lean) {
  Simulation batched(sc);
  Scenario by_agent = sc;
  by_agent.controller.gains.law = "composite_one_by_one";
  auto alone = std::make_unique<Simulation>(by_agent);
  REQUIRE(batched.batched());
  REQUIRE_FALSE(alone->batched());
  int compared = 0;
  while (!batched.finished()) {
    batched.step();
    alone->step();
    const World &a = batched.world(), &b = alone->world();
    REQUIRE(a.com_position() == b.com_position());
    REQUIRE(a.payload_angle() == b.payload_angle());
    if (batched.steps() % 250 != 0) continue;
    for (int i = 0; i < a.robot_count(); ++i) {
      REQUIRE(a.robot_force(i) == b.robot_force(i));
      const auto &p = batched.agents()[i], &q = alone->agents()[i];
      REQUIRE(p.estimates() == q.estimates());
      REQUIRE(p.error_integral() == q.error_integral());
      REQUIRE(p.odometry() == q.odometry());
      const auto &m = batched.measurement(i), &n = alone->measurement(i);  // one that let go: its last
      REQUIRE(m.velocity == n.velocity);
      REQUIRE(m.last_force == n.last_force);
      REQUIRE(m.t == n.t);
    }
    ++compared;
  }
  CHECK(compared >= 10);
  CHECK(batched.measurement(0).has_heading == !lean);  // a lean batch reads no compass
}

// Lean (the velocity sensors alone, as `carry run` reads them) and with every sensor read.
void compare(const Scenario& sc) {
  {
    BuiltinSensorsOnly guard;
    compare_once(sc, true);
  }
  compare_once(sc, false);
}

Scenario scenario(const std::string& name, std::vector<std::string> more = {}) {
  more.push_back("simulation.duration=6");
  return load_scenario(source_path("assets/scenarios/" + name + ".yaml"), more);
}

}  // namespace

TEST_CASE("sandbox: a batched team moves as its agents do one by one, bit for bit", "[sandbox][batch]") {
  SECTION("paper_n6, welded") { compare(scenario("paper_n6")); }
  SECTION("100 robots, rigid") {
    compare(scenario("paper_n6", {"robots={count: 100, placement: even, radius: 0.02}", "simulation.attachment=rigid"}));
  }
  SECTION("failures, noisy and delayed sensors, own gains, a speed profile, a control period") {
    compare(scenario("failures_n6", {"robots.failures=[{robots: [2], time: 2.1, mode: detach}, "
                                     "{robots: [5], time: 3, mode: constant, force: [0.1, 0]}]"}));
    compare(scenario("imperfect_robots"));
    compare(scenario("heterogeneous_team"));
    compare(scenario("speed_profile"));
    compare(scenario("paper_n6", {"controller.control_dt=0.01"}));
  }
}

TEST_CASE("sandbox: only plain teams are batched, and edits carry the state across", "[sandbox][batch]") {
  CHECK_FALSE(Simulation(load_scenario(source_path("assets/courses/clutter.yaml"))).batched());  // avoidance
  CHECK_FALSE(Simulation(scenario("paper_n6", {"controller.kind=composite_one_by_one"})).batched());
  {  // the batch does not project the estimates (controller.coulomb_bound): one by one, the same
     // run while no estimate reaches the bound
    Simulation bounded(scenario("paper_n6", {"controller.coulomb_bound=10"})), batched(scenario("paper_n6"));
    CHECK_FALSE(bounded.batched());
    CHECK(batched.batched());
    while (!batched.finished()) bounded.step(), batched.step();
    CHECK(bounded.world().com_position() == batched.world().com_position());
    CHECK(bounded.agents()[3].estimates() == batched.agents()[3].estimates());
  }
  // The window's edits: the batch's state goes to the agents and on, in a new batch with the
  // new gains, as it does for a team stepped agent by agent.
  Scenario by_agent = scenario("paper_n6");
  by_agent.controller.gains.law = "composite_one_by_one";
  Simulation a(scenario("paper_n6")), b(by_agent);
  for (int k = 0; k < 500; ++k) a.step(), b.step();
  Scenario edited = a.scenario(), edited_b = b.scenario();
  edited.controller.gains.params.set("k", 0.3);
  edited_b.controller.gains.params.set("k", 0.3);
  a.set_parameters(edited);
  b.set_parameters(edited_b);
  CHECK(a.batched());
  CHECK_FALSE(b.batched());
  CHECK(a.agents()[3].estimates() == b.agents()[3].estimates());
  for (int k = 0; k < 500; ++k) a.step(), b.step();
  CHECK(a.world().com_position() == b.world().com_position());
  CHECK(a.agents()[3].estimates() == b.agents()[3].estimates());
}
