#include "sandbox/model/rotation_prediction.h"

#include <cmath>
#include <limits>

#include "agents/control_law.h"

namespace carry::sandbox {

namespace {

// Into (-pi, pi].
double wrap(double a) {
  a = std::remainder(a, 2.0 * M_PI);
  return a <= -M_PI ? a + 2.0 * M_PI : a;
}

SteadyRotation no_steady_rotation() {
  SteadyRotation none;
  none.theta_ss = std::numeric_limits<double>::quiet_NaN();
  none.sigma.setConstant(none.theta_ss);
  return none;
}

// The floor's resistance at v_des, eq. (1): Coulomb and viscous, along the heading [N].
double floor_resistance(const Scenario& s) {
  return s.floor.mu_f * system_mass(s) * s.floor.g + s.floor.mu_v * nominal_speed(s);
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

std::vector<Eigen::Vector2d> task_frame_arms(const Scenario& s) {
  const Eigen::Vector2d com = system_com_local(s);
  const double turn = s.payload.angle - s.task.heading;  // payload frame -> task frame
  const double c = std::cos(turn), sn = std::sin(turn);
  std::vector<Eigen::Vector2d> arms;
  for (const auto& a : s.robots.attach) {
    const Eigen::Vector2d r = a - com;
    arms.emplace_back(c * r.x() - sn * r.y(), sn * r.x() + c * r.y());
  }
  return arms;
}

RotationPrediction predict_rotation(const Scenario& s) {
  std::vector<double> arm, angle;
  for (const auto& r : task_frame_arms(s)) {
    arm.push_back(r.norm());
    angle.push_back(std::atan2(r.y(), r.x()));
  }
  return predict_rotation(arm, angle, s.floor.mu_v, nominal_speed(s));
}

SteadyRotation steady_rotation(const std::vector<Eigen::Vector2d>& arms, double k_i,
                               const std::vector<Eigen::Vector2d>& shares, const Eigen::Vector2d& resistance) {
  if (arms.empty() || shares.size() != arms.size()) return no_steady_rotation();
  SteadyRotation out;
  const double n = static_cast<double>(arms.size());
  Eigen::Vector2d sum_arms = Eigen::Vector2d::Zero(), sum_shares = Eigen::Vector2d::Zero();
  double rho2 = 0.0;
  for (std::size_t i = 0; i < arms.size(); ++i) {
    sum_arms += arms[i];
    sum_shares += shares[i];
    rho2 += arms[i].squaredNorm();
  }
  out.K = k_i * (rho2 - sum_arms.squaredNorm() / n);  // >= 0: |sum r_i|^2 <= N rho^2
  for (std::size_t i = 0; i < arms.size(); ++i) {
    const Eigen::Vector2d w = shares[i] - sum_shares / n + resistance / n;
    out.P += arms[i].x() * w.y() - arms[i].y() * w.x();
    out.Q += arms[i].dot(w);
  }
  const double scale = std::abs(out.K) + std::abs(out.Q) + std::abs(out.P);
  if (std::hypot(out.K + out.Q, out.P) <= 1e-14 * scale) return no_steady_rotation();  // also all zero
  out.theta_ss = std::atan2(out.P, out.K + out.Q);
  const double c = std::cos(out.theta_ss), sn = std::sin(out.theta_ss);
  const Eigen::Vector2d turned(c * sum_arms.x() - sn * sum_arms.y(), sn * sum_arms.x() + c * sum_arms.y());
  const Eigen::Vector2d unbalanced = k_i > 0 ? Eigen::Vector2d((sum_shares - resistance) / (n * k_i)) : Eigen::Vector2d::Zero();
  out.sigma = unbalanced - (turned - sum_arms) / n;
  return out;
}

SteadyRotation steady_rotation_with_shares(const Scenario& s, const std::vector<Eigen::Vector2d>& shares) {
  const agents::Params gains = agents::control_law_params(s.controller.gains);  // with the law's defaults
  if (!gains.has("k_i") || shares.size() != s.robots.attach.size()) return no_steady_rotation();
  const double c = std::cos(s.task.heading), sn = std::sin(s.task.heading);
  std::vector<Eigen::Vector2d> task;  // world frame -> task frame (x along the heading)
  for (const auto& w : shares) task.emplace_back(c * w.x() + sn * w.y(), -sn * w.x() + c * w.y());
  return steady_rotation(task_frame_arms(s), gains.number("k_i"), task, Eigen::Vector2d(floor_resistance(s), 0.0));
}

SteadyRotation steady_rotation_equal_shares(const Scenario& s) {
  const double n = static_cast<double>(s.robots.attach.size());
  const Eigen::Vector2d share = floor_resistance(s) / n * Eigen::Vector2d(std::cos(s.task.heading), std::sin(s.task.heading));
  return steady_rotation_with_shares(s, std::vector<Eigen::Vector2d>(s.robots.attach.size(), share));
}

}  // namespace carry::sandbox
