#include "sandbox/simulation/robot_io.h"

#include <cmath>

namespace carry::sandbox {

VelocitySensor::VelocitySensor(const VelocitySensorDef& def, std::uint64_t seed)
    : def_(def), ideal_(def.ideal()), rng_(seed), ring_(static_cast<std::size_t>(def.delay) + 1, Eigen::Vector2d::Zero()) {
  // Drawn first, and only when asked for, so that the noise of a sensor without it is as before.
  if (def.scale_error > 0.0) scale_ = 1.0 + def.scale_error * obstacles::normal(rng_);
}

Eigen::Vector2d VelocitySensor::measure(const Eigen::Vector2d& truth) {
  Eigen::Vector2d r = scale_ * truth + def_.bias;
  if (def_.noise > 0.0) {
    // Drawn in sequence, y first: the order GCC gave the two draws of one expression before,
    // which the language leaves open (clang's differs), so results stay as they were.
    const double ny = obstacles::normal(rng_);
    const double nx = obstacles::normal(rng_);
    r += def_.noise * Eigen::Vector2d(nx, ny);
  }
  if (def_.quantization > 0.0) r = (r / def_.quantization).array().round().matrix() * def_.quantization;
  ring_[next_] = r;
  next_ = (next_ + 1) % ring_.size();
  if (filled_ < ring_.size()) ++filled_;
  // The oldest kept reading: delay ticks ago, or the first one while fewer have been taken.
  return filled_ < ring_.size() ? ring_.front() : ring_[next_];
}

Eigen::Vector2d Actuator::limit(const Eigen::Vector2d& command) {
  if (failed_) return failed_force_;
  const double n = command.norm();
  if (n <= max_force_) return command;
  ++saturated_;
  return command * (max_force_ / n);
}

void Actuator::fail(FailureMode mode, const Eigen::Vector2d& force) {
  failed_ = true;
  failed_force_ = mode == FailureMode::Constant ? force : Eigen::Vector2d::Zero();
}

}  // namespace carry::sandbox
