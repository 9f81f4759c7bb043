// A convex polygon: `vertices`, 3 to 8 (Box2D's limit), either winding.
#include <cmath>

#include "obstacles/obstacle.h"
#include "obstacles/shape.h"

namespace carry::obstacles {

namespace {

double cross(const Eigen::Vector2d& a, const Eigen::Vector2d& b) { return a.x() * b.y() - a.y() * b.x(); }

std::string polygon_error(const ObstacleDef& o) {
  constexpr double kMinVertex = 5e-3;  // [m] Box2D welds polygon vertices closer than 2.5 mm
  const std::size_t n = o.points.size();
  if (n < 3) return "a polygon needs at least 3 vertices";
  if (n > std::size_t(b2_maxPolygonVertices))
    return "a polygon may have at most " + std::to_string(b2_maxPolygonVertices) + " vertices";
  int sign = 0;
  for (std::size_t i = 0; i < n; ++i) {
    const Eigen::Vector2d& a = o.points[i];
    const Eigen::Vector2d& b = o.points[(i + 1) % n];
    const Eigen::Vector2d& c = o.points[(i + 2) % n];
    for (std::size_t j = i + 1; j < n; ++j)  // in float, as Box2D sees them
      if (b2Distance(to_b2(a), to_b2(o.points[j])) < kMinVertex) return "a polygon has two vertices closer than 5 mm";
    const double turn = cross(b - a, c - b);
    if (std::abs(turn) < 1e-9) return "a polygon has three collinear vertices";
    const int s = turn > 0 ? 1 : -1;
    if (sign != 0 && s != sign) return "a polygon must be convex";
    sign = s;
  }
  // The area as Box2D's centroid computes it: float, relative to the first vertex.
  const b2Vec2 s0 = to_b2(o.points[0]);
  float area = 0.0f;
  for (std::size_t i = 1; i + 1 < n; ++i) area += 0.5f * b2Cross(to_b2(o.points[i]) - s0, to_b2(o.points[i + 1]) - s0);
  if (!(std::abs(area) >= 1e-6f)) return "a polygon has no area (below 1 mm^2 in float)";
  return "";
}

}  // namespace

ShapeTraits polygon_shape() {
  ShapeTraits t;
  t.name = "polygon";
  t.keys = {{"vertices", ShapeField::Points}};
  t.check = polygon_error;
  t.fixtures = [](const ObstacleDef& o) {
    std::vector<std::unique_ptr<b2Shape>> out;
    auto s = std::make_unique<b2PolygonShape>();
    std::vector<b2Vec2> v;
    for (const auto& p : o.points) v.push_back(to_b2(p));
    s->Set(v.data(), int(v.size()));
    out.push_back(std::move(s));
    return out;
  };
  t.outline = [](const ObstacleDef& o, int) { return o.points; };
  t.contains = [](const ObstacleDef& o, const Eigen::Vector2d& p) {  // p on the same side of every edge
    int sign = 0;
    const std::size_t n = o.points.size();
    for (std::size_t k = 0; k < n; ++k) {
      const double c = cross(o.points[(k + 1) % n] - o.points[k], p - o.points[k]);
      if (c == 0.0) continue;
      const int s = c > 0 ? 1 : -1;
      if (sign != 0 && s != sign) return false;
      sign = s;
    }
    return true;
  };
  t.example = [] {
    ObstacleDef o;
    o.shape = "polygon";
    o.points = {{-0.5, -0.4}, {0.6, -0.3}, {0.4, 0.5}, {-0.3, 0.4}};
    return o;
  };
  return t;
}

}  // namespace carry::obstacles
