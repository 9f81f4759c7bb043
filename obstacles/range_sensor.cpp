#include "obstacles/range_sensor.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>

#include "obstacles/obstacle_fixtures.h"

namespace carry::obstacles {

namespace {

// The fixtures that stop rays whose boxes meet the ring's box: one broadphase query
// per robot, so the cost of a ring does not grow with the size of the world. Obstacles
// always; with occlusion the team too, but for the robot's own disc.
class InReach : public b2QueryCallback {
 public:
  std::vector<std::pair<b2Fixture*, int>>* found = nullptr;  // fixture and child index
  std::uint16_t categories = kObstacleCategory;
  const b2Fixture* own = nullptr;
  bool ReportFixture(b2Fixture* f) override {
    if ((f->GetFilterData().categoryBits & categories) != 0 && f != own)
      for (int c = 0; c < f->GetShape()->GetChildCount(); ++c) found->emplace_back(f, c);
    return true;
  }
};

}  // namespace

RangeSensor::RangeSensor(const RangeSensorDef& def, std::uint64_t seed) : def_(def), rng_(seed) {
  if (def.rays < 1 || def.rays > 360 || !(def.range > 0.0) || !(def.noise >= 0.0) ||
      !(def.fov_deg > 0.0 && def.fov_deg <= 360.0))
    throw std::invalid_argument("RangeSensor: needs 1..360 rays, range > 0, noise >= 0 and a fov in (0, 360]");
  const bool full = def.fov_deg >= 360.0;
  const double fov = def.fov_deg * M_PI / 180.0;
  for (int j = 0; j < def.rays; ++j) {  // a narrow ring: centred on its direction, rays mid-cell
    const double a = full ? 2.0 * M_PI * j / def.rays : -0.5 * fov + fov * (j + 0.5) / def.rays;
    directions_.emplace_back(std::cos(a), std::sin(a));
  }
}

void RangeSensor::sense(const b2World& world, const Eigen::Vector2d& origin, std::vector<RangeRay>& out, double turn,
                        const b2Fixture* own) {
  out.resize(directions_.size());
  const b2Vec2 o(float(origin.x()), float(origin.y()));
  InReach query;
  candidates_.clear();
  query.found = &candidates_;
  if (def_.occlusion) query.categories = kObstacleCategory | kTeamCategory, query.own = own;
  const double ct = std::cos(turn), st = std::sin(turn);
  b2AABB box;
  const float r = float(def_.range);
  box.lowerBound = o - b2Vec2(r, r);
  box.upperBound = o + b2Vec2(r, r);
  world.QueryAABB(&query, box);
  for (std::size_t j = 0; j < directions_.size(); ++j) {
    RangeRay& ray = out[j];
    const Eigen::Vector2d& u = directions_[j];
    ray.direction = turn == 0.0 ? u : Eigen::Vector2d(ct * u.x() - st * u.y(), st * u.x() + ct * u.y());
    ray.distance = def_.range;
    ray.hit = false;
    if (candidates_.empty()) continue;
    b2RayCastInput in;
    in.p1 = o;
    in.p2 = o + r * b2Vec2(float(ray.direction.x()), float(ray.direction.y()));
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
