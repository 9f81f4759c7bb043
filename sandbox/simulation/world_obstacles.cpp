// The World's obstacles: building them, editing them (the window), contact counting
// and the team's clearance.

#include <algorithm>

#include <box2d/b2_distance.h>

#include "sandbox/simulation/box2d_support.h"
#include "sandbox/simulation/world.h"

namespace carry::sandbox {

void World::set_obstacles(const std::vector<obstacles::ObstacleDef>& list) {
  if (obstacle_body_) world_->DestroyBody(obstacle_body_);  // and its fixtures and contacts
  obstacle_body_ = nullptr;
  obstacle_fixtures_.clear();
  def_.obstacles = list;
  if (!list.empty()) add_team_fixtures();
  build_obstacles();
}

int World::obstacle_at(const Eigen::Vector2d& p, double reach) const {
  const b2Vec2 q(float(p.x()), float(p.y()));
  const auto& list = def_.obstacles;
  for (int i = static_cast<int>(obstacle_fixtures_.size()) - 1; i >= 0; --i) {  // topmost first
    if (obstacles::is_closed(list[i].shape)) {
      for (const b2Fixture* f : obstacle_fixtures_[i])
        if (f->TestPoint(q)) return i;
    } else {
      const auto& pts = list[i].points;
      for (std::size_t k = 0; k + 1 < pts.size(); ++k) {
        const Eigen::Vector2d a = pts[k], d = pts[k + 1] - a;
        const double t = std::clamp((p - a).dot(d) / d.squaredNorm(), 0.0, 1.0);
        if ((p - (a + t * d)).norm() <= reach) return i;
      }
    }
  }
  return -1;
}

void World::build_obstacles() {
  const auto& list = def_.obstacles;
  if (list.empty()) return;
  b2BodyDef def;  // static, at the origin: fixtures are in world coordinates
  obstacle_body_ = world_->CreateBody(&def);
  for (std::size_t i = 0; i < list.size(); ++i)
    obstacle_fixtures_.push_back(obstacles::add_fixtures(obstacle_body_, list[i], static_cast<int>(i)));
}

bool World::ContactCounter::team_obstacle(b2Contact* c) {
  const uint16 a = c->GetFixtureA()->GetFilterData().categoryBits;
  const uint16 b = c->GetFixtureB()->GetFilterData().categoryBits;
  return (a | b) == (obstacles::kTeamCategory | obstacles::kObstacleCategory);
}

void World::ContactCounter::BeginContact(b2Contact* c) {
  if (!team_obstacle(c)) return;
  ++begun;
  ++touching;
}

void World::ContactCounter::EndContact(b2Contact* c) {
  if (team_obstacle(c)) --touching;
}

void World::ContactCounter::PostSolve(b2Contact* c, const b2ContactImpulse* imp) {
  if (!team_obstacle(c)) return;
  for (int k = 0; k < imp->count; ++k) impulse += imp->normalImpulses[k];
}

namespace {

// Obstacle fixtures whose boxes meet a query box.
class ObstacleQuery : public b2QueryCallback {
 public:
  std::vector<b2Fixture*> found;
  bool ReportFixture(b2Fixture* f) override {
    if (f->GetFilterData().categoryBits & obstacles::kObstacleCategory) found.push_back(f);
    return true;
  }
};

}  // namespace

double World::clearance(double horizon) const {
  double best = horizon;
  if (obstacle_fixtures_.empty()) return best;
  ObstacleQuery q;
  for (const b2Fixture* tf : team_fixtures_) {
    const b2Body* tb = tf->GetBody();
    for (int c = 0; c < tf->GetShape()->GetChildCount(); ++c) {
      b2AABB box;
      tf->GetShape()->ComputeAABB(&box, tb->GetTransform(), c);
      const float h = static_cast<float>(best);
      box.lowerBound -= b2Vec2(h, h);
      box.upperBound += b2Vec2(h, h);
      q.found.clear();
      world_->QueryAABB(&q, box);
      b2DistanceProxy pa;
      pa.Set(tf->GetShape(), c);
      for (const b2Fixture* of : q.found)
        for (int d = 0; d < of->GetShape()->GetChildCount(); ++d) {
          b2DistanceInput in;
          in.proxyA = pa;
          in.proxyB.Set(of->GetShape(), d);
          in.transformA = tb->GetTransform();
          in.transformB = of->GetBody()->GetTransform();
          in.useRadii = true;
          b2SimplexCache cache;
          cache.count = 0;
          b2DistanceOutput out;
          b2Distance(&out, &cache, &in);
          best = std::min(best, static_cast<double>(out.distance));
        }
    }
  }
  return best;
}

}  // namespace carry::sandbox
