// Every registered control and avoidance law, through one harness (as OMPL's
// property tests run one harness over every state space): it is decentralized in
// the sense the code can check, its output a function of its own Measurement
// sequence alone, with no state shared between robots or hidden in the process.

#include <catch2/catch.hpp>
#include <algorithm>

#include "agents/avoidance_law.h"
#include "agents/control_law.h"
#include "agents/law_check.h"
#include "agents/transport_agent.h"

using namespace carry::agents;

TEST_CASE("agents: every registered law depends on its own measurements alone", "[agents][registry]") {
  const std::vector<std::string> laws = control_law_names(), avoidance = avoidance_law_names();
  REQUIRE(laws.size() >= 4);
  REQUIRE(avoidance.size() >= 4);  // firas, gap, vortex, escape
  for (const auto& law : laws) {
    CHECK(check_decentralized(law) == "");
    for (const auto& av : avoidance) CHECK(check_decentralized(law, av) == "");
  }
}

namespace {
double g_shared_sum = 0.0;  // every robot's last speed, added up: state hidden in the process
}  // namespace

// The check itself fails a law that shares state between robots.
TEST_CASE("agents: the decentralization check finds a law that shares state between robots", "[agents][registry]") {
  struct Shared : ControlLaw {
    std::unique_ptr<ControlLaw> clone() const override { return std::make_unique<Shared>(*this); }
    Eigen::Vector2d act(const Measurement& m, const Eigen::Vector2d& target, bool) override {
      g_shared_sum += m.velocity.norm();
      return target * (1.0 + g_shared_sum);
    }
    void set_params(const Params&) override {}
  };
  register_control_law("test_shared", {}, [](const Params&) { return std::make_unique<Shared>(); });
  const std::string why = check_decentralized("test_shared");
  CHECK(why.find("change when another robot is ticked in turn") != std::string::npos);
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
