// A box: `center`, `size` [full width, height], `angle` (or `angle_deg`), counter-clockwise.
#include <cmath>

#include "obstacles/obstacle.h"
#include "obstacles/shape.h"

namespace carry::obstacles {

ShapeTraits box_shape() {
  ShapeTraits t;
  t.name = "box";
  t.keys = {{"center", ShapeField::Center, false}, {"size", ShapeField::Size}, {"angle", ShapeField::Angle, false}};
  t.check = [](const ObstacleDef& o) -> std::string {
    if (!(o.size.x() > kMinFeature && o.size.y() > kMinFeature)) return "a box needs a size above 1 mm on both sides";
    if (!(o.size.x() <= kMaxCoordinate && o.size.y() <= kMaxCoordinate)) return "a box may be at most 1e5 m a side";
    if (!(std::abs(o.angle) <= 1e4)) return "a box's angle must be finite and within +-1e4 rad";
    return "";
  };
  t.fixtures = [](const ObstacleDef& o) {
    std::vector<std::unique_ptr<b2Shape>> out;
    auto s = std::make_unique<b2PolygonShape>();
    s->SetAsBox(float(o.size.x() / 2), float(o.size.y() / 2), to_b2(o.center), float(o.angle));
    out.push_back(std::move(s));
    return out;
  };
  t.outline = [](const ObstacleDef& o, int) {
    const Eigen::Vector2d ex(std::cos(o.angle), std::sin(o.angle)), ey(-ex.y(), ex.x());
    const Eigen::Vector2d hx = 0.5 * o.size.x() * ex, hy = 0.5 * o.size.y() * ey;
    return std::vector<Eigen::Vector2d>{o.center - hx - hy, o.center + hx - hy, o.center + hx + hy, o.center - hx + hy};
  };
  t.contains = [](const ObstacleDef& o, const Eigen::Vector2d& p) {
    const Eigen::Vector2d ex(std::cos(o.angle), std::sin(o.angle)), ey(-ex.y(), ex.x());
    const Eigen::Vector2d r = p - o.center;
    return std::abs(r.dot(ex)) <= 0.5 * o.size.x() && std::abs(r.dot(ey)) <= 0.5 * o.size.y();
  };
  t.example = [] {
    ObstacleDef o;
    o.shape = "box";
    o.center = {0.2, -0.1};
    o.size = {1.0, 0.6};
    o.angle = 0.4;
    return o;
  };
  return t;
}

}  // namespace carry::obstacles
