#pragma once
// A ring of range rays in plain numbers: how it is made (rays, range, noise) and what one
// ray reads. The ring itself, cast in Box2D, is range_sensor.h.

#include <Eigen/Core>

namespace carry::obstacles {

struct RangeSensorDef {
  int rays = 16;       ///< evenly spaced over fov_deg; over 360 degrees the first along world +x; 1..360
  double range = 1.0;  ///< [m], > 0
  double noise = 0.0;  ///< standard deviation of Gaussian noise on each hit distance [m], >= 0
  double rate = 0.0;   ///< scans per second [Hz], the last held between them; 0: one per control tick
  bool occlusion = true;  ///< rays stop at the payload and the teammates too (not at the robot itself)
  double fov_deg = 360.0;  ///< the ring's width [deg], (0, 360]; narrower: centred outward from the payload
};

struct RangeRay {
  Eigen::Vector2d direction = Eigen::Vector2d::UnitX();  ///< unit, world frame
  double distance = 0.0;  ///< to the nearest obstacle along the ray [m]; `range` when none
  bool hit = false;
};

}  // namespace carry::obstacles
