#pragma once
// Between a robot's agent and the world: its velocity sensor and its actuator
// (sandbox/model/robot_hardware.h). An ideal sensor and an unlimited, working actuator
// pass values through untouched, the paper's assumption.

#include <Eigen/Core>
#include <cstdint>
#include <vector>

#include "obstacles/random.h"
#include "sandbox/model/robot_hardware.h"

namespace carry::sandbox {

/// Robot i's velocity reading at a control tick: (1 + s_i) x_i' + bias + N(0, noise^2) per axis,
/// rounded to the quantization step, and `delay` ticks old (the first reading until
/// that many ticks have passed). Its noise comes from its own stream of the seed.
class VelocitySensor {
 public:
  VelocitySensor(const VelocitySensorDef& def, std::uint64_t seed);
  /// Call once per control tick with the true velocity.
  Eigen::Vector2d read(const Eigen::Vector2d& truth) { return ideal_ ? truth : measure(truth); }
  /// The paper's sensor: every reading is the truth, and reading keeps no state.
  bool ideal() const { return ideal_; }
  /// 1 + s_i: the robot's own scale factor, N(1, scale_error^2), drawn once from its stream.
  double scale() const { return scale_; }

 private:
  Eigen::Vector2d measure(const Eigen::Vector2d& truth);

  VelocitySensorDef def_;
  bool ideal_ = true;  // the paper's sensor: the reading is the truth
  obstacles::Rng rng_;
  double scale_ = 1.0;
  std::vector<Eigen::Vector2d> ring_;  // the last delay + 1 readings
  std::size_t next_ = 0, filled_ = 0;
};

/// Robot i's motors: |u_i| capped at max_force (0: no cap), and after a failure the
/// force it fails with (zero, or a constant) whatever the agent asks.
class Actuator {
 public:
  explicit Actuator(double max_force = 0.0) : max_force_(max_force) {}
  /// Inline: the paper's unlimited, working motor costs two tests per tick.
  Eigen::Vector2d apply(const Eigen::Vector2d& command) {
    return failed_ || max_force_ > 0.0 ? limit(command) : command;
  }
  void fail(FailureMode mode, const Eigen::Vector2d& force);
  bool failed() const { return failed_; }
  /// Control ticks at which the command was capped.
  long long saturated_ticks() const { return saturated_; }

 private:
  Eigen::Vector2d limit(const Eigen::Vector2d& command);

  double max_force_ = 0.0;
  bool failed_ = false;
  Eigen::Vector2d failed_force_ = Eigen::Vector2d::Zero();
  long long saturated_ = 0;
};

}  // namespace carry::sandbox
