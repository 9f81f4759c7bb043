#include "sandbox/model/rotation_prediction.h"

#include <cmath>
#include <limits>

namespace carry::sandbox {

namespace {

// Into (-pi, pi].
double wrap(double a) {
  a = std::remainder(a, 2.0 * M_PI);
  return a <= -M_PI ? a + 2.0 * M_PI : a;
}

}  // namespace

RotationPrediction predict_rotation(const std::vector<double>& arm, const std::vector<double>& arm_angle, double mu_v,
                                    double v_des) {
  RotationPrediction p;
  p.arm = arm;
  p.arm_angle = arm_angle;
  const std::size_t n = arm.size();
  double rho2 = 0.0, c = 0.0, s = 0.0;
  for (std::size_t i = 0; i < n; ++i) {
    rho2 += arm[i] * arm[i];  // eq. (13)
    c += arm[i] * std::cos(arm_angle[i]);
    s += arm[i] * std::sin(arm_angle[i]);
  }
  // Eq. (30), D = sum_{i != j} ||r_i|| ||r_j|| cos(theta_i - theta_j), is |sum_i r_i|^2 less
  // the diagonal terms rho^2: O(N), not a cosine per pair (50 million for 10,000 robots).
  p.D = c * c + s * s - rho2;
  p.rho = std::sqrt(rho2);
  p.arm_sum = std::hypot(c, s);
  p.b = n ? mu_v * v_des / static_cast<double>(n) * p.arm_sum : 0.0;  // eq. (12) = eq. (14)
  p.beta = std::atan2(s, c);
  // Eq. (29): sin(theta) (b cos beta - D) + cos(theta) b sin beta = 0.
  const double y = p.b * std::sin(p.beta), x = p.D - p.b * std::cos(p.beta);
  const double scale = p.b + std::abs(p.D) + rho2;
  if (std::hypot(x, y) <= 1e-14 * scale) {
    p.theta_ss = std::numeric_limits<double>::quiet_NaN();
    p.error_norm = p.theta_ss;
    return p;
  }
  const double first = wrap(std::atan2(y, x)), second = wrap(first + M_PI);
  const auto slope = [&](double t) { return p.b * std::cos(t + p.beta) - p.D * std::cos(t); };
  const bool first_stable = slope(first) > slope(second);
  p.roots = first_stable ? std::vector<double>{first, second} : std::vector<double>{second, first};
  p.theta_ss = p.roots.front();
  p.error_norm = std::sqrt(2.0 * rho2 * (1.0 - std::cos(p.theta_ss)));  // eq. (31)
  return p;
}

RotationPrediction predict_rotation(const Scenario& s) {
  const Eigen::Vector2d com = system_com_local(s);
  std::vector<double> arm, angle;
  for (const auto& a : s.robots.attach) {
    const Eigen::Vector2d r = a - com;  // payload frame; the payload starts at s.payload.angle
    arm.push_back(r.norm());
    angle.push_back(wrap(std::atan2(r.y(), r.x()) + s.payload.angle - s.task.heading));
  }
  return predict_rotation(arm, angle, s.floor.mu_v, nominal_speed(s));
}

}  // namespace carry::sandbox
