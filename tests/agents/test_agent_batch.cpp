// The batch of plain agents against the agents themselves: lane by lane, the same force
// and the same state, bit for bit, for each law of composite_law.h, speed profiles and
// per-robot gains; and which agents it refuses.

#include <catch2/catch.hpp>
#include <cmath>
#include <cstdlib>
#include <random>
#include <vector>

#include "agents/agent_batch.h"

using namespace carry::agents;

namespace {

AgentConfig config(const std::string& law, double k, const Eigen::Vector4d& theta0, double heading) {
  AgentConfig c;
  c.gains.law = law;
  c.gains.params.set("k", k);
  c.gains.params.set("k_i", 0.01);
  c.gains.params.set("gamma", Eigen::Vector4d(0.6, 0.5, 0.4, 0.3));
  c.gains.params.set("lambda", 1.0 + k);
  c.gains.params.set("theta0", theta0);
  c.task.v_des = 0.1;
  c.task.heading = Eigen::Vector2d(std::cos(heading), std::sin(heading));
  return c;
}

// Nine robots (two groups of four lanes and one alone), each with its own gains and heading.
std::vector<TransportAgent> team(const std::string& law, const SpeedProfile& profile, bool own_v_des) {
  std::vector<TransportAgent> agents;
  for (int i = 0; i < 9; ++i) {
    AgentConfig c = config(law, 0.1 + 0.05 * i, Eigen::Vector4d(0.01 * i, 0.02, -0.01 * i, 0.1), 0.3 * i);
    c.task.profile = profile;
    if (own_v_des && i == 5) c.task.v_des = 0.2;  // the profile is then not shared
    agents.emplace_back(c);
  }
  return agents;
}

void check_same(const TransportAgent& a, const TransportAgent& b) {
  CHECK(a.estimates() == b.estimates());
  CHECK(a.estimate_rate() == b.estimate_rate());
  CHECK(a.error_integral() == b.error_integral());
  CHECK(a.prediction_error() == b.prediction_error());
  CHECK(a.odometry() == b.odometry());
  CHECK(a.tracked_velocity() == b.tracked_velocity());
  CHECK(a.repulsion() == b.repulsion());
  CHECK(a.frozen() == b.frozen());
}

// Each robot's readings from its own stream; a tick of the batch and of each agent alone.
// Robot 4 lets go at tick 300: it is read no more, and its lane keeps its state.
void run_both(std::vector<TransportAgent> agents, int ticks) {
  std::vector<TransportAgent> alone = agents;
  AgentBatch batch(agents);
  std::mt19937_64 rng(7);
  std::normal_distribution<double> n(0.0, 0.05);
  std::vector<Eigen::Vector2d> force(agents.size(), Eigen::Vector2d::Zero());
  const double dt = 0.002;
  for (int k = 0; k < ticks; ++k) {
    std::vector<Eigen::Vector2d> u(agents.size());
    for (std::size_t i = 0; i < agents.size(); ++i) {
      Measurement m;
      m.velocity = {0.08 + n(rng), n(rng)};
      m.last_force = force[i];
      m.t = k * dt;
      m.dt = dt;
      if (i == 4 && k >= 300) continue;
      u[i] = alone[i].act(m);
      batch.read(static_cast<int>(i), m.velocity, m.last_force);
    }
    batch.tick(k * dt, dt);
    for (std::size_t i = 0; i < agents.size(); ++i) {
      if (i == 4 && k >= 300) continue;
      REQUIRE(batch.force(static_cast<int>(i)) == u[i]);
      force[i] = u[i];
    }
    if (k % 97 == 0) {  // written back mid-run, and again later: the agents carry on from it
      batch.store(agents);
      for (std::size_t i = 0; i < agents.size(); ++i) check_same(agents[i], alone[i]);
    }
  }
  batch.store(agents);
  for (std::size_t i = 0; i < agents.size(); ++i) check_same(agents[i], alone[i]);
  // A batch made from the stored agents goes on as they do.
  AgentBatch again(agents);
  Measurement m;
  m.velocity = {0.1, 0.01};
  m.t = ticks * dt;
  m.dt = dt;
  for (std::size_t i = 0; i < agents.size(); ++i) again.read(static_cast<int>(i), m.velocity, m.last_force);
  again.tick(m.t, m.dt);
  for (std::size_t i = 0; i < agents.size(); ++i) CHECK(again.force(static_cast<int>(i)) == alone[i].act(m));
}

}  // namespace

TEST_CASE("agents: a batch of plain agents steps as each agent does, bit for bit", "[agents][batch]") {
  // ctest runs this case twice: as the processor allows, and with CARRY_NO_AVX2 set (SSE2).
  if (std::getenv("CARRY_NO_AVX2")) CHECK_FALSE(AgentBatch::uses_avx2());
  INFO("the common tick on " << (AgentBatch::uses_avx2() ? "AVX2" : "SSE2"));
  const std::string law = GENERATE("composite", "teb", "peb", "pi");
  SECTION("constant v_des") { run_both(team(law, SpeedProfile{}, false), 600); }
  SECTION("a sine profile, one robot's own v_des") {
    SpeedProfile p;
    p.kind = SpeedProfile::Kind::Sine;
    p.amplitude = 0.5;
    p.period = 0.3;
    run_both(team(law, p, true), 600);
  }
}

TEST_CASE("agents: the batch takes plain agents only", "[agents][batch]") {
  const AgentConfig plain = config("composite", 0.2, Eigen::Vector4d::Zero(), 0.0);
  CHECK(AgentBatch::takes(TransportAgent(plain)));
  AgentConfig route = plain;
  route.task.route.push_back({Eigen::Vector2d::UnitX(), 1.0});
  CHECK_FALSE(AgentBatch::takes(TransportAgent(route)));
  AgentConfig bounded = plain;  // the batch does not project the Coulomb estimate
  bounded.gains.params.set("coulomb_bound", 1.0);
  CHECK_FALSE(AgentBatch::takes(TransportAgent(bounded)));
  AgentConfig avoiding = plain;
  avoiding.avoidance.enabled = true;
  CHECK_FALSE(AgentBatch::takes(TransportAgent(avoiding)));
  std::vector<TransportAgent> mixed = {TransportAgent(plain), TransportAgent(avoiding)};
  CHECK_FALSE(AgentBatch::takes(mixed));
  CHECK_THROWS_AS(AgentBatch(mixed), std::invalid_argument);
  std::vector<TransportAgent> two_laws = {TransportAgent(plain), TransportAgent(config("teb", 0.2, {}, 0.0))};
  CHECK_FALSE(AgentBatch::takes(two_laws));
  // Non-finite readings and steps are refused with the agent's own words.
  std::vector<TransportAgent> one = {TransportAgent(plain)};
  AgentBatch b(one);
  CHECK_THROWS_WITH(b.read(0, {NAN, 0.0}, Eigen::Vector2d::Zero()),
                    Catch::Contains("TransportAgent: measured velocity must be finite"));
  b.read(0, {0.1, 0.0}, Eigen::Vector2d::Zero());
  b.tick(0.0, 0.002);
  b.read(0, {0.1, 0.0}, Eigen::Vector2d::Zero());
  CHECK_THROWS_WITH(b.tick(0.002, 0.0), Catch::Contains("TransportAgent: dt must be finite and > 0"));
}
