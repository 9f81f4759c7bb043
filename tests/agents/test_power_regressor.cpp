// The filtered power regressor of eqs. (17)-(19), and in particular the
// filtered-derivative identity F[q'] = q - lambda F[q] - e^{-lambda t} q(0),
// against closed-form filtered signals.

#include <catch2/catch.hpp>
#include <cmath>

#include "agents/power_regressor.h"

using carry::agents::PowerRegressor;
using Catch::Matchers::WithinAbs;

namespace {

const double kLambda = 0.8;
double F1(double t) { return (1.0 - std::exp(-kLambda * t)) / kLambda; }  // F[1]
double Fsin(double w, double t) {  // F[sin wt]
  return (kLambda * std::sin(w * t) - w * std::cos(w * t) + w * std::exp(-kLambda * t)) /
         (kLambda * kLambda + w * w);
}
double Fcos(double w, double t) {  // F[cos wt]
  return (kLambda * std::cos(w * t) + w * std::sin(w * t) - kLambda * std::exp(-kLambda * t)) /
         (kLambda * kLambda + w * w);
}

}  // namespace

TEST_CASE("agents: filtered regressor matches analytic filtered signals", "[agents][regressor]") {
  // Velocity x' = (v0 + A sin t, 0), input power P cos t. Then
  //   q' = v0 A cos t + (A^2/2) sin 2t          (so w1 = F[q'] without any x'')
  //   |x'|^2 = v0^2 + 2 v0 A sin t + (A^2/2)(1 - cos 2t).
  const double v0 = 0.3, A = 0.2, P = 0.5, h = 1e-3;
  PowerRegressor reg(kLambda);
  reg.start({v0, 0.0}, P);
  double worst = 0.0;
  for (int k = 1; k <= 15000; ++k) {
    const double t = k * h;
    reg.update({v0 + A * std::sin(t), 0.0}, P * std::cos(t), h);
    const Eigen::RowVector4d w = reg.w();
    const double w1 = v0 * A * Fcos(1, t) + 0.5 * A * A * Fsin(2, t);
    const double w2 = v0 * F1(t) + A * Fsin(1, t);
    const double w4 = v0 * v0 * F1(t) + 2 * v0 * A * Fsin(1, t) + 0.5 * A * A * (F1(t) - Fcos(2, t));
    worst = std::max({worst, std::abs(w(0) - w1), std::abs(w(1) - w2), std::abs(w(2)),
                      std::abs(w(3) - w4), std::abs(reg.zeta() - P * Fcos(1, t))});
  }
  CHECK(worst < 1e-6);
}

TEST_CASE("agents: filtered regressor is exact for a mass under a constant force", "[agents][regressor]") {
  // A free mass m pushed by a constant u from rest: x' = (u/m) t, so the power
  // u.x' = m x'.x'' exactly; eq. (19) with Theta = [m, 0, 0, 0] must give zeta = w1 m.
  const double m = 1.3, u = 0.4, h = 0.01;
  PowerRegressor reg(kLambda);
  reg.start({0.0, 0.0}, 0.0);
  for (int k = 1; k <= 2000; ++k) {
    const double v = u / m * k * h;
    reg.update({v, 0.0}, u * v, h);
    // q is quadratic in t, so the first-order hold leaves an O(h^2) error.
    REQUIRE_THAT(reg.w()(0) * m, WithinAbs(reg.zeta(), 1e-5));
  }
}
