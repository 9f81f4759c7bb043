#pragma once
// A robot's ring of range rays against obstacle fixtures only: the payload and the
// teammates are invisible to it. One broadphase query (b2World::QueryAABB) finds
// the obstacles within reach of the ring; each ray is then cast against those
// alone, so the cost does not grow with the number of obstacles in the world.

#include <box2d/box2d.h>

#include <Eigen/Core>
#include <cstdint>
#include <utility>
#include <vector>

#include "obstacles/random.h"
#include "obstacles/range_scan.h"

namespace carry::obstacles {

class RangeSensor {
 public:
  /// `seed` drives the noise (each robot gets its own substream).
  RangeSensor(const RangeSensorDef& def, std::uint64_t seed);

  /// Casts the ring from `origin` (world) and writes one RangeRay per ray into `out`. The
  /// ring is turned by `turn` [rad] (a narrow ring's centre direction; 0 for a full ring:
  /// its first ray along +x). With occlusion the team's fixtures stop rays too, but `own`
  /// (the robot's own disc) does not.
  void sense(const b2World& world, const Eigen::Vector2d& origin, std::vector<RangeRay>& out, double turn = 0.0,
             const b2Fixture* own = nullptr);
  const RangeSensorDef& def() const { return def_; }

 private:
  RangeSensorDef def_;
  std::vector<Eigen::Vector2d> directions_;
  Rng rng_;
  std::vector<std::pair<b2Fixture*, int>> candidates_;  // scratch: fixtures within reach
};

}  // namespace carry::obstacles
