#pragma once
// A robot's ring of range rays against obstacle fixtures only: the payload and the
// teammates are invisible to it unless it is occluded. One broadphase query
// (b2World::QueryAABB) finds the shapes within reach of the ring, so the cost does not
// grow with the number of obstacles in the world; each shape is then cast against
// the few rays whose directions can meet it, not against the whole ring.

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
  struct Span {
    int first, count;  // rays first.. first + count - 1, wrapping round a full ring
  };
  Span rays_between(double from, double to) const;
  Span rays_meeting(const b2Shape& shape, const b2Transform& xf, int child, const Eigen::Vector2d& origin,
                    double turn) const;

  RangeSensorDef def_;
  std::vector<Eigen::Vector2d> directions_;
  std::vector<b2Vec2> reaches_;  // each unturned ray's far end from its start, as the cast takes it
  double per_step_ = 0.0;     // rays per radian of the ring [1/rad]
  double first_angle_ = 0.0;  // ray 0's angle from the ring's turn [rad]
  Rng rng_;
  std::vector<std::pair<b2Fixture*, int>> candidates_;  // scratch: fixtures within reach
  std::vector<Span> spans_;                             // scratch: the rays each candidate may meet
  std::vector<b2Vec2> turned_;                          // scratch: reaches_ turned by a scan's turn
  std::vector<float> nearest_;                          // scratch: each ray's nearest hit, as a fraction
};

}  // namespace carry::obstacles
