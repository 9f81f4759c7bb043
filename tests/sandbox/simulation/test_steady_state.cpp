// The paper's Section IV relations checked from first principles on the Box2D runs:
// the closed forms of eq. (11) for the rotation's share of each robot's velocity
// integral, and the steady state that eqs. (29)-(31) describe: the team's forces
// balance the floor's resistance with no moment, and what is left of sigma follows
// from the rotation and from the part of the resistance the estimates do not carry.

#include <catch2/catch.hpp>
#include <cmath>
#include <sstream>

#include "sandbox/model/rotation_prediction.h"
#include "sandbox/model/scenario_loader.h"
#include "sandbox/simulation/reduced_model.h"
#include "sandbox/simulation/simulation.h"
#include "sandbox/simulation/world.h"
#include "test_support.h"

using namespace carry::sandbox;
using carry::test::source_path;

namespace {

Eigen::Matrix2d rotation(double a) {
  Eigen::Matrix2d r;
  r << std::cos(a), -std::sin(a), std::sin(a), std::cos(a);
  return r;
}

// sigma of eq. (6) in the world frame: x_o - x_o(0) - v_des d t, with x_o and theta
// kept in double (world.h).
Eigen::Vector2d sigma_world(const Simulation& sim) {
  return sim.world().com_position() - sim.initial_com() -
         sim.scenario().task.v_des * sim.world().time() * sim.heading();
}

}  // namespace

TEST_CASE("paper: each robot's velocity integral is sigma plus the closed form of eq. (11)", "[paper]") {
  // Robot i sits at r_i from the centre of mass; with the payload turned by theta,
  // int s_i = x_i - x_i(0) - v_des d t = sigma + (R(theta) - I) r_i(0). In the task frame
  // the second term is [-eta_is, eta_ic] of eq. (11). The agents integrate their own
  // velocities (trapezoid); the right side comes from the bodies' positions alone.
  for (const char* name : {"paper_n3", "paper_n6"}) {
    Simulation sim(load_scenario(source_path(std::string("assets/scenarios/") + name + ".yaml")));
    const int n = sim.world().robot_count();
    std::vector<Eigen::Vector2d> r0;
    for (int i = 0; i < n; ++i) r0.push_back(sim.world().robot_position(i) - sim.initial_com());
    double worst = 0.0, largest_rotation_term = 0.0;
    carry::test::run_loop(sim, [&](const Simulation& sim) {
      if (sim.steps() % 500 != 0) return;
      const Eigen::Matrix2d turn = rotation(sim.world().payload_angle() - sim.initial_angle()) - Eigen::Matrix2d::Identity();
      const Eigen::Vector2d sigma = sigma_world(sim);
      for (int i = 0; i < n; ++i) {
        const Eigen::Vector2d expected = sigma + turn * r0[i];
        worst = std::max(worst, (sim.agents()[i].error_integral() - expected).norm());
        largest_rotation_term = std::max(largest_rotation_term, (turn * r0[i]).norm());
      }
    });
    // The agents' trapezoid and Box2D's x += h v differ by at most h (|s(0)| + 2 |s|) / 2
    // over the whole run (the sums telescope); every robot starts at rest, |s| <= v_des.
    const double tol = 2.0 * sim.world().dt() * sim.scenario().task.v_des;
    INFO(name << ": largest |(R - I) r_i| " << largest_rotation_term << " m, worst mismatch " << worst
              << " m, bound " << tol << " m");
    CHECK(worst < tol);
    if (std::string(name) == "paper_n3") CHECK(largest_rotation_term > 100.0 * tol);  // it turns 40 degrees
  }
}

TEST_CASE("paper: at steady state the forces balance the floor, with no moment, and set sigma", "[paper]") {
  // The PI team takes far longer to settle (its integral must grow to the whole
  // resistance): 3000 s.
  for (const std::string kind : {"composite", "pi"}) {
    Simulation sim(load_scenario(source_path("assets/scenarios/paper_n3.yaml"),
                                 {"controller.kind=" + kind, kind == "pi" ? "simulation.duration=3000" : "simulation.duration=300"}));
    const World& w = sim.world();
    const int n = w.robot_count();
    std::vector<Eigen::Vector2d> r0;
    for (int i = 0; i < n; ++i) r0.push_back(w.robot_position(i) - sim.initial_com());
    carry::test::run_loop(sim);

    const Scenario& sc = sim.scenario();
    const double resistance = sc.floor.mu_f * w.total_mass() * sc.floor.g + sc.floor.mu_v * sc.task.v_des;
    Eigen::Vector2d force = Eigen::Vector2d::Zero(), carried = Eigen::Vector2d::Zero();
    double moment = 0.0;
    for (int i = 0; i < n; ++i) {
      const Eigen::Vector2d u = w.robot_force(i), r = w.robot_position(i) - w.com_position();
      force += u;
      moment += r.x() * u.y() - r.y() * u.x();
      const Eigen::Vector4d& th = sim.agents()[i].estimates();
      carried += th.segment<2>(1) + th(3) * w.robot_velocity(i);  // a_if^ + a_iv^ x_i'
    }
    INFO(kind << ": force " << force.transpose() << ", resistance " << resistance << ", moment " << moment);
    // Newton at steady state: the team pushes exactly against the floor, eq. (1).
    CHECK((force - resistance * sim.heading()).norm() < 1e-3 * resistance);
    CHECK(std::abs(moment) < 1e-3 * resistance);
    // With s_i = 0, sum_i u_i = -k_I sum_i int s_i + carried; with the kinematics above,
    // N sigma = (carried - resistance d) / k_I - (R(theta) - I) sum_i r_i(0): what the
    // estimates leave of the resistance is held by the integral. With carried = resistance d
    // this is |sigma| = sqrt(2 (1 - cos theta)) |sum_i r_i| / N, the counterpart of eq. (31)
    // derived here from the kinematics directly (|sum_i r_i|^2 = rho^2 + D of eq. (30)).
    Eigen::Vector2d sum_r = Eigen::Vector2d::Zero();
    for (const auto& r : r0) sum_r += r;
    const Eigen::Matrix2d turn = rotation(w.payload_angle() - sim.initial_angle()) - Eigen::Matrix2d::Identity();
    const double k_i = sc.controller.gains.params.number("k_i");
    const Eigen::Vector2d expected = ((carried - resistance * sim.heading()) / k_i - turn * sum_r) / n;
    const Eigen::Vector2d sigma = sigma_world(sim);
    INFO("sigma " << sigma.transpose() << ", expected " << expected.transpose());
    CHECK((sigma - expected).norm() < 0.01 * std::max(sigma.norm(), 0.01));
  }
}

// The steady state derived from eqs. (1)-(3) (steady_rotation_equal_shares) against both
// integrators: the double-precision reduced model and the Box2D world, three robots at
// random on the paper's payload, the PI law with every robot's estimates at an equal share
// of the floor's resistance. Eq. (29) misses the same runs by tens of degrees.
TEST_CASE("paper: with equal shares the runs settle where the steady state of eqs. (1)-(3) says", "[paper][slow]") {
  Scenario sc = load_scenario(source_path("assets/scenarios/paper_n6.yaml"),
                              {"robots={count: 3, placement: random, mass: 0.05, radius: 0.03}", "simulation.seed=1"});
  const int n = 3;
  const double f = sc.floor.mu_f * system_mass(sc) * sc.floor.g;
  std::ostringstream theta0;
  theta0.precision(17);
  theta0 << "controller={kind: pi, k: 0.2, k_i: 0.05, theta0: [" << system_mass(sc) / n << ", "
         << f / n * std::cos(sc.task.heading) << ", " << f / n * std::sin(sc.task.heading) << ", "
         << sc.floor.mu_v / n << "]}";
  sc = load_scenario(source_path("assets/scenarios/paper_n6.yaml"),
                     {"robots={count: 3, placement: random, mass: 0.05, radius: 0.03}", "simulation.seed=1",
                      theta0.str(), "simulation.duration=1000"});
  const SteadyRotation predicted = steady_rotation_equal_shares(sc);
  const double deg = 180.0 / M_PI;
  carry::test::ReducedModel reduced(sc);
  while (!reduced.finished()) reduced.step();
  Simulation sim(sc);
  carry::test::run_loop(sim);
  const double world_theta = sim.world().payload_angle() - sim.initial_angle();
  const double reduced_theta = reduced.angle() - sc.payload.angle;
  INFO("predicted " << predicted.theta_ss * deg << " deg, reduced model " << reduced_theta * deg << ", world "
                    << world_theta * deg << "; eq. (29) " << predict_rotation(sc).theta_ss * deg);
  CHECK(std::abs(predicted.theta_ss * deg) > 30.0);  // a placement that turns far
  CHECK_THAT(reduced_theta * deg, Catch::Matchers::WithinAbs(predicted.theta_ss * deg, 0.1));
  CHECK_THAT(world_theta * deg, Catch::Matchers::WithinAbs(predicted.theta_ss * deg, 0.1));
  CHECK_THAT(reduced.sigma().norm(), Catch::Matchers::WithinRel(predicted.sigma.norm(), 0.01));
  CHECK_THAT(sim.tracking().sigma.norm(), Catch::Matchers::WithinRel(predicted.sigma.norm(), 0.01));
  CHECK(std::abs(predict_rotation(sc).theta_ss - predicted.theta_ss) * deg > 30.0);
}
