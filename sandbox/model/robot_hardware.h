#pragma once
// What each robot is beyond its body: its velocity sensor, its actuator's limit, the
// failure it may suffer, and per-robot controller gains (a heterogeneous team). The
// paper assumes none of these: ideal sensors, unbounded forces, identical robots. The
// defaults keep that, so a file without these keys runs the paper's team.

#include <Eigen/Core>
#include <optional>
#include <vector>

#include "agents/controller_config.h"

namespace carry::sandbox {

/// Robot i's own velocity measurement: x_i' + bias + noise, quantized, `delay` ticks old.
struct VelocitySensorDef {
  double noise = 0.0;                               ///< Gaussian sigma per axis [m/s], >= 0
  Eigen::Vector2d bias = Eigen::Vector2d::Zero();   ///< [m/s]
  double quantization = 0.0;                        ///< step of the reading [m/s]; 0: none
  int delay = 0;                                    ///< control ticks, >= 0
  /// Sigma of each robot's own scale factor error s_i, drawn once: the reading is (1 + s_i) x_i'
  /// (an optical-flow sensor's height, a wheel's radius) [-], >= 0.
  double scale_error = 0.0;
  bool ideal() const {
    return noise == 0.0 && bias.isZero() && quantization == 0.0 && delay == 0 && scale_error == 0.0;
  }
};

enum class FailureMode {
  Stop,      ///< pushes no more (u_i = 0), still welded
  Constant,  ///< pushes a constant force whatever its controller says
  Detach,    ///< lets go: it leaves the payload, which carries on without its mass
};

/// One failure event: the robots listed fail at `time`.
struct FailureDef {
  std::vector<int> robots;  ///< 0-based indices (files number robots 1 to N); drawn from the seed for `count`
  double time = 0.0;        ///< [s], >= 0
  FailureMode mode = FailureMode::Stop;
  Eigen::Vector2d force = Eigen::Vector2d::Zero();  ///< constant: the force, world frame [N]
};

/// `robots.overrides[k]`: robot `robot` differs from the team (its mass lives in RobotsDef).
struct RobotOverrideDef {
  int robot = 0;  ///< 0-based (the file's number minus 1)
  std::optional<agents::ControllerGains> gains;  ///< the controller block with this robot's keys applied
  std::optional<double> max_force;
  std::optional<VelocitySensorDef> velocity_sensor;
};

/// The team-wide keys of `robots:` beyond the bodies, and the exceptions.
struct TeamDef {
  VelocitySensorDef velocity_sensor;
  double max_force = 0.0;  ///< cap on |u_i| [N]; 0: none
  std::vector<FailureDef> failures;
  std::vector<RobotOverrideDef> overrides;
};

/// One robot's resolved hardware and gains.
struct RobotHardwareDef {
  agents::ControllerGains gains;
  VelocitySensorDef velocity_sensor;
  double max_force = 0.0;
  std::optional<FailureDef> failure;  ///< the one event it is in, if any
};

/// Robot i's: the team's values with its override applied.
RobotHardwareDef robot_hardware(const TeamDef& team, const agents::ControllerGains& gains, int i);

}  // namespace carry::sandbox
