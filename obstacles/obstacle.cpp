#include "obstacles/obstacle.h"

#include <algorithm>
#include <cmath>
#include <memory>

#include "obstacles/obstacle_fixtures.h"
#include "obstacles/shape.h"

namespace carry::obstacles {

std::vector<std::unique_ptr<b2Shape>> edge_chain(const ObstacleDef& o) {
  std::vector<std::unique_ptr<b2Shape>> out;
  for (std::size_t i = 0; i + 1 < o.points.size(); ++i) {
    auto s = std::make_unique<b2EdgeShape>();
    s->SetTwoSided(to_b2(o.points[i]), to_b2(o.points[i + 1]));
    out.push_back(std::move(s));
  }
  return out;
}

bool is_closed(const std::string& shape) { return shape_traits(shape).closed; }

std::string geometry_error(const ObstacleDef& o) {
  const auto inside = [](const Eigen::Vector2d& p) {
    return std::isfinite(p.x()) && std::isfinite(p.y()) && std::abs(p.x()) <= kMaxCoordinate &&
           std::abs(p.y()) <= kMaxCoordinate;
  };
  const std::string outside = "coordinates must be finite and within +-1e5 m (Box2D works in float)";
  const ShapeTraits& t = shape_traits(o.shape);
  for (const auto& k : t.keys)
    if (k.field == ShapeField::Center && !inside(o.center)) return "a centre's " + outside;
  for (const auto& p : o.points)
    if (!inside(p)) return "a point's " + outside;
  return t.check(o);
}

bool contains(const ObstacleDef& o, const Eigen::Vector2d& p) { return shape_traits(o.shape).contains(o, p); }

std::vector<Eigen::Vector2d> outline(const ObstacleDef& o, int segments) {
  return shape_traits(o.shape).outline(o, segments);
}

void bounds(const ObstacleDef& o, Eigen::Vector2d& lo, Eigen::Vector2d& hi) {
  const ShapeTraits& t = shape_traits(o.shape);
  if (t.bounds) return t.bounds(o, lo, hi);  // exact, not the outline's polygon
  const auto pts = outline(o);
  lo = hi = pts.front();
  for (const auto& p : pts) lo = lo.cwiseMin(p), hi = hi.cwiseMax(p);
}

std::vector<b2Fixture*> add_fixtures(b2Body* body, const ObstacleDef& o, int index) {
  std::vector<b2Fixture*> out;
  for (const auto& shape : shape_traits(o.shape).fixtures(o)) {
    b2FixtureDef fd;
    fd.shape = shape.get();
    fd.friction = 0.3f;
    fd.filter.categoryBits = kObstacleCategory;
    fd.filter.maskBits = kTeamCategory;
    fd.userData.pointer = static_cast<uintptr_t>(index) + 1;
    out.push_back(body->CreateFixture(&fd));
  }
  return out;
}

bool overlaps(const ObstacleDef& o, const b2Shape& shape, const b2Transform& xf) {
  b2Transform identity;
  identity.SetIdentity();
  for (const auto& s : shape_traits(o.shape).fixtures(o))
    for (int c = 0; c < s->GetChildCount(); ++c)
      for (int d = 0; d < shape.GetChildCount(); ++d)
        if (b2TestOverlap(s.get(), c, &shape, d, identity, xf)) return true;
  return false;
}

}  // namespace carry::obstacles
