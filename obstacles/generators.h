#pragma once
// Course generators: seeded random clutter, corridors, slaloms. Each returns
// plain ObstacleDefs; the same seed gives the same course.

#include <Eigen/Core>
#include <cstdint>
#include <string>
#include <vector>

#include "obstacles/obstacle.h"

namespace carry::obstacles {

/// A disc no generated obstacle may touch (start, goal, user zones).
struct KeepOut {
  Eigen::Vector2d center = Eigen::Vector2d::Zero();
  double radius = 1.0;  ///< [m], >= 0
};

struct ClutterDef {
  int count = 10;            ///< how many obstacles, or 0 to use `density`
  double density = 0.0;      ///< obstacles per square metre of the region, when count is 0
  Eigen::Vector2d region_min{-5.0, -5.0}, region_max{5.0, 5.0};  ///< where centres fall [m]
  double size_min = 0.2, size_max = 0.6;  ///< circle diameter or box side [m], 0 < min <= max
  bool boxes = true, circles = true;       ///< which shapes to draw from
  std::vector<KeepOut> keep_out;
};

/// Throws std::invalid_argument when `count` obstacles cannot be placed outside the keep-out zones.
std::vector<ObstacleDef> random_clutter(const ClutterDef& def, std::uint64_t seed);

struct CorridorDef {
  Eigen::Vector2d from{0.0, 0.0}, to{10.0, 0.0};  ///< its centre line [m]
  double width = 3.0;                             ///< wall to wall [m], > 0
};
/// Two walls parallel to the centre line, `width` apart.
std::vector<ObstacleDef> corridor(const CorridorDef& def);

struct SlalomDef {
  Eigen::Vector2d from{0.0, 0.0}, to{20.0, 0.0};  ///< the straight line the posts straddle [m]
  int posts = 4;                                  ///< >= 1, evenly spaced strictly between the ends
  double offset = 0.8;                            ///< post centres alternate this far left and right [m]
  double radius = 0.4;                            ///< [m], > 0
};
std::vector<ObstacleDef> slalom(const SlalomDef& def);

}  // namespace carry::obstacles
