// A wall: the segment `from` to `to`, two-sided.
#include "obstacles/obstacle_fixtures.h"
#include "obstacles/shape.h"

namespace carry::obstacles {

ShapeTraits wall_shape() {
  ShapeTraits t;
  t.name = "wall";
  t.keys = {{"from", ShapeField::From}, {"to", ShapeField::To}};
  t.closed = false;
  t.check = [](const ObstacleDef& o) -> std::string {
    if (o.points.size() != 2) return "a wall needs exactly 2 points";
    if ((o.points[1] - o.points[0]).norm() < kMinFeature) return "a wall is shorter than 1 mm";
    return "";
  };
  t.fixtures = edge_chain;
  t.outline = [](const ObstacleDef& o, int) { return o.points; };
  t.contains = [](const ObstacleDef&, const Eigen::Vector2d&) { return false; };
  t.example = [] {
    ObstacleDef o;
    o.shape = "wall";
    o.points = {{-0.5, 0.0}, {0.5, 0.3}};
    return o;
  };
  return t;
}

}  // namespace carry::obstacles
