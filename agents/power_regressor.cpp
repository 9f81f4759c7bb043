#include "agents/power_regressor.h"

namespace carry::agents {

PowerRegressor::PowerRegressor(double lambda) : lambda_(lambda), filter_(lambda) {}

Eigen::Vector4d PowerRegressor::signals(const Eigen::Vector2d& v, double power) {
  return {v.x(), v.y(), v.squaredNorm(), power};
}

void PowerRegressor::start(const Eigen::Vector2d& velocity, double power) {
  q_ = 0.5 * velocity.squaredNorm();
  initial_ = q_;
  filter_.start(signals(velocity, power));
}

void PowerRegressor::update(const Eigen::Vector2d& velocity, double power, double h) {
  const double speed2 = velocity.squaredNorm();
  q_ = 0.5 * speed2;
  filter_.step(Eigen::Vector4d(velocity.x(), velocity.y(), speed2, power), h);
  if (initial_ != 0.0) initial_ *= filter_.step_decay();  // robots starting at rest skip this
}

Eigen::RowVector4d PowerRegressor::w() const {
  const auto& y = filter_.output();
  Eigen::RowVector4d w;
  // eq. (19), first entry by the filtered-derivative identity above.
  w << q_ - 0.5 * lambda_ * y(2) - initial_, y(0), y(1), y(2);
  return w;
}

}  // namespace carry::agents
