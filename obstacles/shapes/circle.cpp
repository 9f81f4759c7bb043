// A disc: `center`, `radius`.
#include <cmath>

#include "obstacles/obstacle.h"
#include "obstacles/shape.h"

namespace carry::obstacles {

ShapeTraits circle_shape() {
  ShapeTraits t;
  t.name = "circle";
  t.keys = {{"center", ShapeField::Center, false}, {"radius", ShapeField::Radius}};
  t.check = [](const ObstacleDef& o) -> std::string {
    if (!(o.radius > kMinFeature)) return "a circle needs a radius above 1 mm";
    if (!(o.radius <= kMaxCoordinate)) return "a circle's radius may be at most 1e5 m";
    return "";
  };
  t.fixtures = [](const ObstacleDef& o) {
    std::vector<std::unique_ptr<b2Shape>> out;
    auto s = std::make_unique<b2CircleShape>();
    s->m_p = to_b2(o.center);
    s->m_radius = float(o.radius);
    out.push_back(std::move(s));
    return out;
  };
  t.outline = [](const ObstacleDef& o, int segments) {
    std::vector<Eigen::Vector2d> pts;
    for (int k = 0; k < segments; ++k) {
      const double a = 2 * M_PI * k / segments;
      pts.push_back(o.center + o.radius * Eigen::Vector2d(std::cos(a), std::sin(a)));
    }
    return pts;
  };
  t.contains = [](const ObstacleDef& o, const Eigen::Vector2d& p) { return (p - o.center).squaredNorm() <= o.radius * o.radius; };
  t.bounds = [](const ObstacleDef& o, Eigen::Vector2d& lo, Eigen::Vector2d& hi) {
    lo = o.center - Eigen::Vector2d::Constant(o.radius);
    hi = o.center + Eigen::Vector2d::Constant(o.radius);
  };
  t.example = [] {
    ObstacleDef o;
    o.shape = "circle";
    o.center = {0.1, 0.2};
    o.radius = 0.5;
    return o;
  };
  return t;
}

}  // namespace carry::obstacles
