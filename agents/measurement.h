#pragma once
// What one robot knows at a control tick. Only its own readings: the paper's
// controller (Remark 3.1) needs nothing about the payload, the team or the floor.

#include <Eigen/Core>
#include <vector>

namespace carry::agents {

/// One ray of the robot's own range sensor.
struct RangeReading {
  /// Unit, in the world frame as the robot's compass gives it (turned by the compass's error).
  Eigen::Vector2d direction = Eigen::Vector2d::UnitX();
  double distance = 0.0;  ///< to the sensed obstacle point [m]; meaningless when !hit
  bool hit = false;       ///< an obstacle within the sensor's range along this ray
};

struct Measurement {
  Eigen::Vector2d velocity = Eigen::Vector2d::Zero();    ///< own velocity x_i' in the world frame [m/s]
  Eigen::Vector2d last_force = Eigen::Vector2d::Zero();  ///< own force applied since the last tick [N]
  double t = 0.0;                                        ///< time [s], >= 0
  double dt = 0.0;  ///< time since the last tick [s], > 0 (ignored on the first tick)
  /// Own orientation from the robot's compass (the one its range rays are given in), world
  /// frame [rad]; a robot welded to the payload turns with it. Read only by avoidance laws
  /// that ask for it (AvoidanceLaw::uses_compass); has_heading false: no compass
  /// (sensing.heading.enabled: false).
  double heading = 0.0;
  bool has_heading = false;
  std::vector<RangeReading> ranges;  ///< own range readings, the latest scan; empty without a sensor
  double range_age = 0.0;            ///< how long ago that scan was taken [s]
  /// Which scan `ranges` holds (0: none yet), unique in the process: a scanner holding its
  /// last scan writes it into a Measurement only once, not at every tick.
  unsigned long long range_scan = 0;
};

}  // namespace carry::agents
