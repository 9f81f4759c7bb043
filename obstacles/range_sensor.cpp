#include "obstacles/range_sensor.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>

#include "obstacles/obstacle_fixtures.h"

namespace carry::obstacles {

namespace {

bool is_obstacle(const b2Fixture* f) { return (f->GetFilterData().categoryBits & kObstacleCategory) != 0; }

// The obstacle fixtures whose boxes meet the ring's box: one broadphase query
// per robot, so the cost of a ring does not grow with the size of the world.
class ObstaclesInReach : public b2QueryCallback {
 public:
  std::vector<std::pair<b2Fixture*, int>>* found = nullptr;  // fixture and child index
  bool ReportFixture(b2Fixture* f) override {
    if (is_obstacle(f))
      for (int c = 0; c < f->GetShape()->GetChildCount(); ++c) found->emplace_back(f, c);
    return true;
  }
};

}  // namespace

RangeSensor::RangeSensor(const RangeSensorDef& def, std::uint64_t seed) : def_(def), rng_(seed) {
  if (def.rays < 1 || def.rays > 360 || !(def.range > 0.0) || !(def.noise >= 0.0))
    throw std::invalid_argument("RangeSensor: needs 1..360 rays, range > 0 and noise >= 0");
  for (int j = 0; j < def.rays; ++j) {
    const double a = 2.0 * M_PI * j / def.rays;
    directions_.emplace_back(std::cos(a), std::sin(a));
  }
}

void RangeSensor::sense(const b2World& world, const Eigen::Vector2d& origin, std::vector<RangeRay>& out) {
  out.resize(directions_.size());
  const b2Vec2 o(float(origin.x()), float(origin.y()));
  ObstaclesInReach query;
  candidates_.clear();
  query.found = &candidates_;
  b2AABB box;
  const float r = float(def_.range);
  box.lowerBound = o - b2Vec2(r, r);
  box.upperBound = o + b2Vec2(r, r);
  world.QueryAABB(&query, box);
  for (std::size_t j = 0; j < directions_.size(); ++j) {
    RangeRay& ray = out[j];
    ray.direction = directions_[j];
    ray.distance = def_.range;
    ray.hit = false;
    if (candidates_.empty()) continue;
    b2RayCastInput in;
    in.p1 = o;
    in.p2 = o + r * b2Vec2(float(directions_[j].x()), float(directions_[j].y()));
    in.maxFraction = 1.0f;
    for (const auto& [f, child] : candidates_) {
      b2RayCastOutput hit;
      if (f->RayCast(&hit, in, child) && hit.fraction < in.maxFraction) {
        in.maxFraction = hit.fraction;  // only nearer hits from here on
        ray.hit = true;
      }
    }
    if (!ray.hit) continue;
    ray.distance = in.maxFraction * def_.range;
    if (def_.noise > 0.0) ray.distance = std::clamp(ray.distance + def_.noise * normal(rng_), 0.0, def_.range);
  }
}

}  // namespace carry::obstacles
