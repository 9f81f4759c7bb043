// Every registered control and avoidance law, through one harness (as OMPL's
// property tests run one harness over every state space): it is decentralized in
// the sense the code can check, its output a function of its own Measurement
// sequence alone, with no state shared between robots or hidden in the process.

#include <catch2/catch.hpp>
#include <cmath>
#include <random>

#include "agents/avoidance_law.h"
#include "agents/control_law.h"
#include "agents/transport_agent.h"

using namespace carry::agents;

namespace {

std::vector<Measurement> readings(std::uint32_t seed, int ticks) {
  std::mt19937 rng(seed);
  std::uniform_real_distribution<double> v(-0.2, 0.2), d(0.05, 1.5), angle(0.0, 2.0 * M_PI);
  std::vector<Measurement> out;
  for (int k = 0; k < ticks; ++k) {
    Measurement m;
    m.velocity = {v(rng), v(rng)};
    m.last_force = {v(rng), v(rng)};
    m.t = 0.01 * k;
    m.dt = 0.01;
    m.heading = angle(rng);  // the robot's compass (read by a law that uses_compass(): gap with heading_hold)
    m.has_heading = true;
    for (int r = 0; r < 8; ++r) {
      const double a = angle(rng);
      m.ranges.push_back({Eigen::Vector2d(std::cos(a), std::sin(a)), d(rng), r % 2 == 0});
    }
    out.push_back(m);
  }
  return out;
}

// A law's parameters at their defaults (variant 0), or each moved off its default within its
// range (variant 1: zero to 0.2, others by half again, or by a quarter less at the range's end),
// so that every declared key, such as gap's heading_hold, is run at a value of its own.
Params variant(const ParamTable& table, int which) {
  Params p(table);
  if (which == 0) return p;
  for (const auto& spec : table) {
    std::vector<double> v = spec.value;
    for (double& x : v) {
      const double up = x == 0.0 ? 0.2 : 1.5 * x;
      x = spec.range.contains(up) ? up : 0.75 * x;
    }
    p.set(spec.key, v);
  }
  return p;
}

AgentConfig config_with(const std::string& law, const std::string& avoidance, int which) {
  AgentConfig c;
  c.gains.law = law;
  c.gains.params = variant(control_law_table(law), which);
  c.task.heading = Eigen::Vector2d(std::cos(0.5), std::sin(0.5));
  c.avoidance.enabled = !avoidance.empty();
  if (!avoidance.empty()) {
    c.avoidance.law = avoidance;
    c.avoidance.laws[avoidance] = variant(avoidance_law_table(avoidance), which);
  }
  c.avoidance.windup = Windup::Freeze;
  return c;
}

}  // namespace

TEST_CASE("agents: every registered law depends on its own measurements alone", "[agents][registry]") {
  const std::vector<std::string> laws = control_law_names(), avoidance = avoidance_law_names();
  REQUIRE(laws.size() >= 4);
  REQUIRE(avoidance.size() >= 4);  // firas, gap, vortex, escape
  for (const auto& law : laws)
    for (const std::string& av : [&] {
           std::vector<std::string> all = {std::string()};  // none, then every registered avoidance law
           all.insert(all.end(), avoidance.begin(), avoidance.end());
           return all;
         }())
      for (const int which : {0, 1}) {
      INFO("law " << law << ", avoidance '" << av << "', parameters " << (which ? "off their defaults" : "at their defaults"));
      const AgentConfig c = config_with(law, av, which);
      const auto mine = readings(1, 200), other = readings(2, 200);
      // Robot A alone; robots A and B ticked in turn, as a team is; a copy of A made
      // half-way. A's forces must not depend on B, nor the copy's on the original.
      TransportAgent alone(c), a(c), b(c);
      std::vector<Eigen::Vector2d> forces;
      for (const auto& m : mine) forces.push_back(alone.act(m));
      std::unique_ptr<TransportAgent> copy;
      for (std::size_t k = 0; k < mine.size(); ++k) {
        const Eigen::Vector2d u = a.act(mine[k]);
        b.act(other[k]);
        CHECK(u == forces[k]);
        CHECK(u.allFinite());
        if (k == 100) copy = std::make_unique<TransportAgent>(a);
        if (copy && k > 100) CHECK(copy->act(mine[k]) == forces[k]);
      }
    }
}

TEST_CASE("agents: unknown law names are refused with the known ones", "[agents][registry]") {
  ControllerGains g;
  g.law = "no_such_law";
  try {
    make_control_law(g);
    FAIL("no exception");
  } catch (const std::invalid_argument& e) {
    CHECK(std::string(e.what()).find("composite") != std::string::npos);
  }
  AvoidanceGains a;
  a.law = "no_such_law";
  CHECK_THROWS_AS(make_avoidance_law(a), std::invalid_argument);
}

TEST_CASE("agents: a law registered by the user is found by name", "[agents][registry]") {
  struct Constant : ControlLaw {
    std::unique_ptr<ControlLaw> clone() const override { return std::make_unique<Constant>(*this); }
    Eigen::Vector2d act(const Measurement&, const Eigen::Vector2d& target, bool) override { return 2.0 * target; }
    void set_params(const Params&) override {}
  };
  register_control_law("test_constant", {}, [](const Params&) { return std::make_unique<Constant>(); });
  const auto names = control_law_names();
  CHECK(std::find(names.begin(), names.end(), "test_constant") != names.end());
  AgentConfig c;
  c.gains.law = "test_constant";
  TransportAgent agent(c);
  Measurement m;
  CHECK(agent.act(m) == 2.0 * c.task.v_des * c.task.heading);
}
