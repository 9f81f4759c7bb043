// The paper's steady-state prediction, eqs. (12)-(14) and (29)-(31), on placements
// worked by hand, and its identities on random ones.

#include <catch2/catch.hpp>
#include <nlohmann/json.hpp>

#include <cmath>
#include <random>

#include "sandbox/model/rotation_prediction.h"
#include "sandbox/model/scenario_loader.h"
#include "test_support.h"

using namespace carry::sandbox;
using Catch::Matchers::WithinAbs;
using Catch::Matchers::WithinRel;

namespace {

Scenario team(const std::string& attach, double heading_deg = 0.0) {
  return carry::test::scenario_from("payload: {size: [2.0, 2.0], mass: 1.0}\nrobots: {mass: 0.05, attach: " + attach +
                                    "}\ntask: {v_des: 0.1, heading_deg: " + std::to_string(heading_deg) +
                                    "}\nfloor: {mu_v: 0.3}\n");
}

}  // namespace

TEST_CASE("prediction: two robots at (1, 0) and (0, 1) of a 1 kg payload, worked by hand", "[prediction]") {
  // The system's centre of mass: 0.05 (1, 1) / 1.1 = (1/22, 1/22). The arms
  // r_1 = (21, -1)/22 and r_2 = (-1, 21)/22: rho^2 = 2 (441 + 1)/484 = 221/121,
  // D = 2 r_1.r_2 = 2 (-21 - 21)/484 = -21/121, sum r_i = (10/11)(1, 1), so
  // b = (0.3 * 0.1 / 2) 10 sqrt(2)/11 = 0.15 sqrt(2)/11 and beta = pi/4.
  // tan theta = b sin beta / (D - b cos beta) = (0.15/11) / (-21/121 - 0.15/11) = -1.65/22.65;
  // the stable root is the one near 0 (slope b cos(theta + beta) - D cos theta > 0 there).
  const RotationPrediction p = predict_rotation(team("[[1, 0], [0, 1]]"));
  CHECK_THAT(p.rho * p.rho, WithinRel(221.0 / 121.0, 1e-12));
  CHECK_THAT(p.D, WithinRel(-21.0 / 121.0, 1e-12));
  CHECK_THAT(p.b, WithinRel(0.15 * std::sqrt(2.0) / 11.0, 1e-12));
  CHECK_THAT(p.beta, WithinAbs(M_PI / 4.0, 1e-12));
  CHECK_THAT(p.theta_ss, WithinAbs(std::atan(-1.65 / 22.65), 1e-12));
  REQUIRE(p.roots.size() == 2);
  CHECK_THAT(p.roots[1], WithinAbs(std::atan(-1.65 / 22.65) + M_PI, 1e-12));
  CHECK_THAT(p.error_norm, WithinRel(std::sqrt(2.0 * 221.0 / 121.0 * (1.0 - std::cos(std::atan(-1.65 / 22.65)))), 1e-12));
}

TEST_CASE("prediction: a team symmetric about its centre of mass does not turn", "[prediction]") {
  // Four robots at the corners: sum r_i = 0, so b = 0 and eq. (29) is D sin theta = 0 with
  // D = -rho^2 < 0 (rho^2 + D = |sum r_i|^2 = 0): roots 0 (stable) and pi.
  const RotationPrediction p = predict_rotation(team("[[1, 1], [-1, 1], [-1, -1], [1, -1]]", 40.0));
  CHECK_THAT(p.b, WithinAbs(0.0, 1e-15));
  CHECK_THAT(p.D, WithinRel(-8.0, 1e-12));
  CHECK_THAT(p.rho, WithinRel(std::sqrt(8.0), 1e-12));
  CHECK_THAT(p.theta_ss, WithinAbs(0.0, 1e-12));
  CHECK_THAT(p.error_norm, WithinAbs(0.0, 1e-12));
  REQUIRE(p.roots.size() == 2);
  CHECK_THAT(std::abs(p.roots[1]), WithinAbs(M_PI, 1e-12));
}

TEST_CASE("prediction: one robot turns the payload until it leads along the heading", "[prediction]") {
  // N = 1: D = 0 (no pairs), b = mu_v v_des ||r|| and beta = theta_1, so eq. (29) is
  // sin(theta + theta_1) = 0; the stable root is theta = -theta_1: the arm points along
  // the target direction. Robot at (1, 0) in the payload frame, heading pi/2: theta_1 is
  // about -pi/2 (the centre of mass moves 0.05/1.05 towards the robot), theta_ss = +pi/2.
  const RotationPrediction p = predict_rotation(team("[[1, 0]]", 90.0));
  CHECK(p.D == 0.0);
  CHECK_THAT(p.b, WithinRel(0.3 * 0.1 * (1.0 - 0.05 / 1.05), 1e-12));
  CHECK_THAT(p.arm_angle[0], WithinAbs(-M_PI / 2.0, 1e-12));
  CHECK_THAT(p.theta_ss, WithinAbs(M_PI / 2.0, 1e-12));
}

TEST_CASE("prediction: without viscous friction two perpendicular arms leave eq. (29) degenerate", "[prediction]") {
  // mu_v = 0 gives b = 0, and perpendicular arms D = 2 r_1.r_2 = 0: every angle solves it.
  const RotationPrediction p = predict_rotation({1.0, 2.0}, {0.3, 0.3 + M_PI / 2.0}, 0.0, 0.1);
  CHECK(p.roots.empty());
  CHECK(std::isnan(p.theta_ss));
}

TEST_CASE("prediction: on random placements both roots solve eq. (29), one is stable, rho^2 + D = |sum r_i|^2",
          "[prediction]") {
  std::mt19937 rng(29);
  std::uniform_real_distribution<double> length(0.1, 2.0), angle(-M_PI, M_PI);
  for (int trial = 0; trial < 200; ++trial) {
    const int n = 1 + trial % 16;
    std::vector<double> r, a;
    double x = 0, y = 0;
    for (int i = 0; i < n; ++i) {
      r.push_back(length(rng));
      a.push_back(angle(rng));
      x += r.back() * std::cos(a.back());
      y += r.back() * std::sin(a.back());
    }
    const RotationPrediction p = predict_rotation(r, a, 0.3, 0.1);
    INFO("trial " << trial << ", N = " << n);
    double pairs = 0.0;  // eq. (30) as the paper writes it, every ordered pair i != j
    for (int i = 0; i < n; ++i)
      for (int j = 0; j < n; ++j)
        if (i != j) pairs += r[i] * r[j] * std::cos(a[i] - a[j]);
    CHECK_THAT(p.D, WithinAbs(pairs, 1e-9));
    CHECK_THAT(p.rho * p.rho + p.D, WithinAbs(x * x + y * y, 1e-9));
    CHECK_THAT(p.b, WithinRel(0.03 / n * std::hypot(x, y), 1e-12));
    REQUIRE(p.roots.size() == 2);
    for (double t : p.roots) CHECK_THAT(p.b * std::sin(t + p.beta) - p.D * std::sin(t), WithinAbs(0.0, 1e-12));
    const auto slope = [&](double t) { return p.b * std::cos(t + p.beta) - p.D * std::cos(t); };
    CHECK(slope(p.roots[0]) > 0.0);
    CHECK(slope(p.roots[1]) < 0.0);
  }
}

TEST_CASE("prediction: carry run's summary holds the prediction beside the simulated values", "[prediction]") {
  const std::string dir = carry::test::temp_dir("prediction_summary");
  const std::string file = carry::test::source_path("assets/scenarios/paper_n3.yaml");
  const auto r = carry::test::run_carry("run '" + file + "' --set simulation.duration=20 --out '" + dir + "'");
  REQUIRE(r.exit_code == 0);
  const auto j = nlohmann::json::parse(carry::test::read_text(dir + "/summary.json"));
  const RotationPrediction p = predict_rotation(load_scenario(file));
  const auto& q = j.at("prediction");
  CHECK_THAT(q.at("theta_ss_deg").get<double>(), WithinRel(p.theta_ss * 180.0 / M_PI, 1e-12));
  CHECK_THAT(q.at("error_norm").get<double>(), WithinRel(p.error_norm, 1e-12));
  CHECK(q.at("simulated_theta_deg").get<double>() == j.at("total_rotation_deg").get<double>());
  const SteadyRotation steady = steady_rotation_equal_shares(load_scenario(file));
  CHECK_THAT(q.at("steady_theta_ss_deg").get<double>(), WithinRel(steady.theta_ss * 180.0 / M_PI, 1e-12));
  CHECK_THAT(q.at("steady_error_norm").get<double>(), WithinRel(steady.sigma.norm(), 1e-12));
  CHECK(std::isfinite(q.at("own_steady_theta_deg").get<double>()));
  CHECK_THAT(q.at("simulated_error_norm").get<double>(),
             WithinRel(std::hypot(j.at("final_sigma_x").get<double>(), j.at("final_drift").get<double>()), 1e-12));
}

// The steady state from eqs. (1)-(3) directly (steady_rotation): robots carrying equal
// shares of the resistance. Worked by hand: arms (1, 0) and (0, 1), k_I = 0.1, F = (1, 0):
// rho^2 = 2, S = (1, 1), K = 0.1 (2 - 2/2) = 0.1; w_i = F/2 = (0.5, 0), so
// P = S x w = -0.5 and Q = S . w = 0.5: theta_ss = atan2(-0.5, 0.6).
TEST_CASE("steady state: two robots with equal shares, worked by hand", "[prediction]") {
  const std::vector<Eigen::Vector2d> arms = {{1.0, 0.0}, {0.0, 1.0}};
  const Eigen::Vector2d F(1.0, 0.0);
  const SteadyRotation s = steady_rotation(arms, 0.1, {F / 2, F / 2}, F);
  CHECK_THAT(s.K, WithinAbs(0.1, 1e-15));
  CHECK_THAT(s.P, WithinAbs(-0.5, 1e-15));
  CHECK_THAT(s.Q, WithinAbs(0.5, 1e-15));
  const double t = std::atan2(-0.5, 0.6);
  CHECK_THAT(s.theta_ss, WithinAbs(t, 1e-15));
  // sigma = -(R(theta) - I) S / 2: the rotation's share of the robots' integrals, averaged.
  const Eigen::Vector2d turned(std::cos(t) - std::sin(t), std::sin(t) + std::cos(t));
  CHECK_THAT(s.sigma.x(), WithinAbs(-(turned.x() - 1.0) / 2, 1e-15));
  CHECK_THAT(s.sigma.y(), WithinAbs(-(turned.y() - 1.0) / 2, 1e-15));
  // Any equal shares give the same rotation (here none: the PI law's integrals carry F);
  // sigma then holds the integrals' share, -(F - sum c_i) / (N k_I).
  const SteadyRotation pi = steady_rotation(arms, 0.1, {Eigen::Vector2d::Zero(), Eigen::Vector2d::Zero()}, F);
  CHECK_THAT(pi.theta_ss, WithinAbs(t, 1e-15));
  CHECK_THAT(pi.sigma.x(), WithinAbs(s.sigma.x() - 1.0 / (2 * 0.1), 1e-12));
  // A team symmetric about its centre of mass does not turn, whatever the resistance.
  const SteadyRotation sym = steady_rotation({{1, 0}, {-1, 0}, {0, 0.5}, {0, -0.5}}, 0.1, std::vector<Eigen::Vector2d>(4, F / 4), F);
  CHECK_THAT(sym.theta_ss, WithinAbs(0.0, 1e-15));
  CHECK(sym.sigma.norm() < 1e-15);
}

// The root balances force and moment, each summed robot by robot (not through P and Q),
// for random placements and random shares; K >= 0 (Cauchy-Schwarz) and the root is stable.
TEST_CASE("steady state: on random teams the root balances the forces and the moment", "[prediction]") {
  std::mt19937 rng(11);
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  for (int trial = 0; trial < 200; ++trial) {
    const int n = 1 + trial % 16;
    std::vector<Eigen::Vector2d> arms, shares;
    for (int i = 0; i < n; ++i) arms.emplace_back(u(rng), 0.5 * u(rng)), shares.emplace_back(0.3 * u(rng), 0.3 * u(rng));
    const Eigen::Vector2d F(1.0 + u(rng), 0.2 * u(rng));
    const double k_i = 0.01 + 0.1 * (u(rng) + 1.0);
    const SteadyRotation s = steady_rotation(arms, k_i, shares, F);
    INFO("trial " << trial << ", N = " << n);
    REQUIRE(std::isfinite(s.theta_ss));
    CHECK(s.K >= -1e-15);
    const double c = std::cos(s.theta_ss), sn = std::sin(s.theta_ss);
    Eigen::Vector2d force = -F;
    auto moment = [&](double t) {
      double m = 0.0;
      for (int i = 0; i < n; ++i) {
        const Eigen::Vector2d r(std::cos(t) * arms[i].x() - std::sin(t) * arms[i].y(),
                                std::sin(t) * arms[i].x() + std::cos(t) * arms[i].y());
        const Eigen::Vector2d integral = s.sigma + r - arms[i];  // sigma + (R - I) r_i
        const Eigen::Vector2d ui = -k_i * integral + shares[i];   // eq. (3) at s_i = 0
        m += r.x() * ui.y() - r.y() * ui.x();
      }
      return m;
    };
    for (int i = 0; i < n; ++i) {
      const Eigen::Vector2d r(c * arms[i].x() - sn * arms[i].y(), sn * arms[i].x() + c * arms[i].y());
      force += -k_i * (s.sigma + r - arms[i]) + shares[i];
    }
    CHECK(force.norm() < 1e-12);
    CHECK(std::abs(moment(s.theta_ss)) < 1e-12);
    CHECK(moment(s.theta_ss + 1e-4) < moment(s.theta_ss - 1e-4));  // the moment turns it back
  }
}
