#pragma once
// Course generators: seeded random clutter, traps and passages, corridors, slaloms. Each
// returns plain ObstacleDefs; the same seed gives the same course.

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

/// Concave obstacles across a line, open towards its start: a U (three walls) or an L (two,
/// the open side drawn), each `count` of them at a random place along the line (in its
/// middle 80 %, at least a mouth's width apart where they fit) and a random sideways
/// offset within +-offset, mouth width and depth drawn from their ranges.
struct TrapDef {
  Eigen::Vector2d from{0.0, 0.0}, to{20.0, 0.0};  ///< the line the team follows [m]
  int count = 1;                                  ///< >= 1
  double width_min = 2.0, width_max = 3.0;        ///< the mouth, wall to wall [m], 0 < min <= max
  double depth_min = 1.5, depth_max = 4.0;        ///< from the mouth to the far wall [m], 0 < min <= max
  double offset = 0.5;                            ///< the trap's centre off the line, at most [m], >= 0
  bool u = true, l = true;                        ///< which kinds to draw from
};
std::vector<ObstacleDef> traps(const TrapDef& def, std::uint64_t seed);

/// Walls across a line, evenly spaced strictly between its ends, each with one opening of
/// a width drawn from [opening_min, opening_max] whose centre lies within +-offset of the
/// line; each wall reaches `span` to either side of the line.
struct PassageDef {
  Eigen::Vector2d from{0.0, 0.0}, to{20.0, 0.0};  ///< [m]
  int walls = 1;                                  ///< >= 1
  double opening_min = 1.5, opening_max = 2.5;    ///< [m], 0 < min <= max
  double offset = 0.5;                            ///< [m], >= 0, below span - opening_max / 2
  double span = 5.0;                              ///< [m], > 0
};
std::vector<ObstacleDef> passages(const PassageDef& def, std::uint64_t seed);

}  // namespace carry::obstacles
