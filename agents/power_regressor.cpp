#include "agents/power_regressor.h"

namespace carry::agents {

PowerRegressor::PowerRegressor(double lambda) : lambda_(lambda), filter_(lambda) {}

Eigen::Matrix<double, 5, 1> PowerRegressor::signals(const Eigen::Vector2d& v, double power) {
  const double speed2 = v.squaredNorm();
  Eigen::Matrix<double, 5, 1> x;
  x << 0.5 * speed2, v.x(), v.y(), speed2, power;
  return x;
}

void PowerRegressor::start(const Eigen::Vector2d& velocity, double power) {
  q_ = q0_ = 0.5 * velocity.squaredNorm();
  filter_.start(signals(velocity, power));
}

void PowerRegressor::update(const Eigen::Vector2d& velocity, double power, double h) {
  q_ = 0.5 * velocity.squaredNorm();
  filter_.step(signals(velocity, power), h);
}

Eigen::RowVector4d PowerRegressor::w() const {
  const auto& y = filter_.output();
  Eigen::RowVector4d w;
  // eq. (19), first entry by the filtered-derivative identity above.
  w << q_ - lambda_ * y(0) - filter_.decay() * q0_, y(1), y(2), y(3);
  return w;
}

}  // namespace carry::agents
