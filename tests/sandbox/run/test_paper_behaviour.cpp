// The paper's Section V simulations (N = 3 and N = 6) with the shipped
// placements: convergence, the effect of team size, what adaptation buys over
// the PI controller, welds, and determinism.

#include <catch2/catch.hpp>
#include <cmath>
#include <map>

#include "sandbox/model/scenario_loader.h"
#include "sandbox/recording/summary.h"
#include "sandbox/run/run.h"
#include "sandbox/run/step_loop.h"
#include "sandbox/simulation/simulation.h"
#include "sandbox/simulation/world.h"
#include "test_support.h"

using namespace carry::sandbox;
using carry::test::read_text;
using carry::test::source_path;
using carry::test::temp_dir;
using Catch::Matchers::WithinRel;

namespace {

struct Outcome {
  Eigen::Vector2d velocity, sigma;
  double omega = 0, rotation = 0, max_attachment_error = 0, settle = -1, mass = 0;
  Eigen::Vector2d coulomb_sum = Eigen::Vector2d::Zero();
  int robots = 0;
};

Outcome simulate(const std::string& name, const std::vector<std::string>& overrides = {}) {
  static std::map<std::string, Outcome> cache;  // each run is deterministic: reuse it
  std::string key = name;
  for (const auto& o : overrides) key += " " + o;
  if (cache.count(key)) return cache[key];
  Simulation sim(load_scenario(source_path("assets/scenarios/" + name + ".yaml"), overrides));
  SummaryRecorder rec;
  StepLoop loop(sim);
  loop.add(rec);
  loop.run();
  Outcome o;
  o.velocity = sim.world().com_velocity();
  o.sigma = sim.tracking().sigma;
  o.omega = sim.world().payload_angular_velocity();
  o.rotation = sim.world().payload_angle() - sim.initial_angle();
  o.max_attachment_error = rec.max_attachment_error();
  o.settle = rec.settle_time(sim);
  o.mass = sim.world().total_mass();
  o.robots = sim.world().robot_count();
  for (const auto& a : sim.agents()) o.coulomb_sum += a.estimates().segment<2>(1);
  return cache[key] = o;
}

const double kVdes = 0.1, kGamma = M_PI / 6;

}  // namespace

TEST_CASE("paper: both teams converge to v_des along gamma = pi/6", "[paper]") {
  const std::string name = GENERATE("paper_n3", "paper_n6");
  const Outcome o = simulate(name);
  INFO(name << ": v = " << o.velocity.transpose() << ", omega = " << o.omega);
  CHECK(std::abs(o.velocity.norm() - kVdes) < 0.01 * kVdes);
  CHECK(std::abs(o.omega) < 1e-3);
  CHECK(std::abs(std::atan2(o.velocity.y(), o.velocity.x()) - kGamma) < 0.01);
  // Theta~ -> 0 (Section IV): the team's Coulomb estimates add up to mu_f m g along the motion.
  const double truth = 0.1 * o.mass * 9.81;
  CHECK_THAT(o.coulomb_sum.norm(), WithinRel(truth, 0.05));
  CHECK(std::abs(std::atan2(o.coulomb_sum.y(), o.coulomb_sum.x()) - kGamma) < 0.01);
}

TEST_CASE("paper: welds hold every robot within 1 mm of its attachment point", "[paper]") {
  const std::string name = GENERATE("paper_n3", "paper_n6");
  CHECK(simulate(name).max_attachment_error < 1e-3);
}

TEST_CASE("paper: six robots drift and rotate less than three", "[paper]") {
  const Outcome n3 = simulate("paper_n3"), n6 = simulate("paper_n6");
  INFO("drift " << n3.sigma.y() << " vs " << n6.sigma.y() << ", rotation " << n3.rotation << " vs "
                << n6.rotation);
  CHECK(std::abs(n6.sigma.y()) < std::abs(n3.sigma.y()));
  CHECK(std::abs(n6.rotation) < std::abs(n3.rotation));
}

TEST_CASE("paper: without adaptation the PI controller lags by the friction over N k_I", "[paper]") {
  // At steady state every s_i = 0 and the team's force sum_i -k_I int s_i balances the
  // friction mu_f m g + mu_v v_des; with little rotation int s_i = sigma, so the
  // payload trails its target by sigma_x = -(mu_f m g + mu_v v_des) / (N k_I).
  const Outcome pi = simulate("paper_n6", {"controller.kind=pi"});
  const Outcome adaptive = simulate("paper_n6");
  const double lag = -(0.1 * pi.mass * 9.81 + 0.3 * kVdes) / (pi.robots * 0.01);
  CHECK_THAT(pi.sigma.x(), WithinRel(lag, 0.01));
  CHECK(std::abs(adaptive.sigma.x()) < 0.05 * std::abs(lag));
  // ... and it takes far longer to reach the speed: k v_des per robot cannot break stiction.
  CHECK(pi.settle > 100.0);
  CHECK(adaptive.settle > 0.0);
  CHECK(adaptive.settle < 30.0);
}

TEST_CASE("paper: controllers at their own rate hold their forces between ticks", "[paper]") {
  // control_dt = 10 dt: a zero-order hold. Forces change only on the ticks, every tenth
  // step counted from the first; the team still converges to v_des along the heading.
  Simulation sim(load_scenario(source_path("assets/scenarios/paper_n6.yaml"), {"controller.control_dt=0.02"}));
  const int n = sim.world().robot_count();
  std::vector<Eigen::Vector2d> held(n, Eigen::Vector2d::Zero());
  int changed_off_tick = 0, ticks_with_change = 0;
  carry::test::run_loop(sim, [&](const Simulation& sim) {
    const long long k = sim.steps() - 1;  // the step just taken
    bool changed = false;
    for (int i = 0; i < n; ++i) {
      changed = changed || sim.world().robot_force(i) != held[i];
      held[i] = sim.world().robot_force(i);
    }
    if (changed && k % 10 != 0) ++changed_off_tick;
    if (changed && k % 10 == 0) ++ticks_with_change;
  });
  CHECK(changed_off_tick == 0);
  CHECK(ticks_with_change > 0.9 * sim.steps() / 10);
  const Eigen::Vector2d v = sim.world().com_velocity();
  CHECK(std::abs(v.norm() - kVdes) < 0.01 * kVdes);
  CHECK(std::abs(std::atan2(v.y(), v.x()) - kGamma) < 0.01);
}

TEST_CASE("sandbox: the same scenario and seed give byte-identical telemetry", "[sandbox][determinism]") {
  const Scenario sc = load_scenario(source_path("assets/scenarios/paper_n3.yaml"),
                                    {"simulation.duration=60", "robots={count: 4, placement: random}"});
  RunOptions a, b;
  a.out_dir = temp_dir("determinism_a");
  b.out_dir = temp_dir("determinism_b");
  const RunResult ra = run_scenario(sc, a), rb = run_scenario(sc, b);
  const std::string ta = read_text(ra.telemetry_path), tb = read_text(rb.telemetry_path);
  CHECK(ta.size() > 10000);
  CHECK(ta == tb);
}
