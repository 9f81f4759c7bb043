// A capsule (a stadium): every point within `radius` of the segment `from`-`to`. Box2D 2.4
// has no capsule, so its fixtures are two discs at the ends and a box between them.
#include <algorithm>
#include <cmath>

#include "obstacles/obstacle.h"
#include "obstacles/shape.h"

namespace carry::obstacles {

namespace {

double distance_to_segment(const Eigen::Vector2d& p, const Eigen::Vector2d& a, const Eigen::Vector2d& b) {
  const Eigen::Vector2d ab = b - a;
  const double t = std::clamp((p - a).dot(ab) / ab.squaredNorm(), 0.0, 1.0);
  return (p - (a + t * ab)).norm();
}

}  // namespace

ShapeTraits capsule_shape() {
  ShapeTraits t;
  t.name = "capsule";
  t.keys = {{"from", ShapeField::From}, {"to", ShapeField::To}, {"radius", ShapeField::Radius}};
  t.check = [](const ObstacleDef& o) -> std::string {
    if (!(o.radius > kMinFeature)) return "a capsule needs a radius above 1 mm";
    if (!(o.radius <= kMaxCoordinate)) return "a capsule's radius may be at most 1e5 m";
    if (o.points.size() != 2 || (o.points[1] - o.points[0]).norm() < kMinFeature)
      return "a capsule needs 'from' and 'to' at least 1 mm apart (a circle otherwise)";
    return "";
  };
  t.fixtures = [](const ObstacleDef& o) {
    std::vector<std::unique_ptr<b2Shape>> out;
    for (const auto& end : o.points) {
      auto disc = std::make_unique<b2CircleShape>();
      disc->m_p = to_b2(end);
      disc->m_radius = float(o.radius);
      out.push_back(std::move(disc));
    }
    const Eigen::Vector2d d = o.points[1] - o.points[0];
    auto body = std::make_unique<b2PolygonShape>();
    body->SetAsBox(float(0.5 * d.norm()), float(o.radius), to_b2(0.5 * (o.points[0] + o.points[1])),
                   float(std::atan2(d.y(), d.x())));
    out.push_back(std::move(body));
    return out;
  };
  t.outline = [](const ObstacleDef& o, int segments) {
    // Half a circle round each end, counter-clockwise: the `to` end first.
    const Eigen::Vector2d d = (o.points[1] - o.points[0]).normalized();
    const double a0 = std::atan2(d.y(), d.x());
    const int half = std::max(2, segments / 2);
    std::vector<Eigen::Vector2d> pts;
    for (int end = 0; end < 2; ++end)
      for (int k = 0; k <= half; ++k) {
        const double a = a0 - M_PI / 2 + M_PI * end + M_PI * k / half;
        pts.push_back(o.points[1 - end] + o.radius * Eigen::Vector2d(std::cos(a), std::sin(a)));
      }
    return pts;
  };
  t.contains = [](const ObstacleDef& o, const Eigen::Vector2d& p) {
    return distance_to_segment(p, o.points[0], o.points[1]) <= o.radius;
  };
  t.bounds = [](const ObstacleDef& o, Eigen::Vector2d& lo, Eigen::Vector2d& hi) {
    lo = o.points[0].cwiseMin(o.points[1]) - Eigen::Vector2d::Constant(o.radius);
    hi = o.points[0].cwiseMax(o.points[1]) + Eigen::Vector2d::Constant(o.radius);
  };
  t.example = [] {
    ObstacleDef o;
    o.shape = "capsule";
    o.points = {{-0.4, -0.2}, {0.5, 0.3}};
    o.radius = 0.25;
    return o;
  };
  return t;
}

}  // namespace carry::obstacles
