// Connected walls through `points` (at least 2).
#include "obstacles/obstacle_fixtures.h"
#include "obstacles/shape.h"

namespace carry::obstacles {

ShapeTraits polyline_shape() {
  ShapeTraits t;
  t.name = "polyline";
  t.keys = {{"points", ShapeField::Points}};
  t.closed = false;
  t.check = [](const ObstacleDef& o) -> std::string {
    if (o.points.size() < 2) return "a polyline needs at least 2 points";
    for (std::size_t i = 0; i + 1 < o.points.size(); ++i)
      if ((o.points[i + 1] - o.points[i]).norm() < kMinFeature) return "a polyline has a segment shorter than 1 mm";
    return "";
  };
  t.fixtures = edge_chain;
  t.outline = [](const ObstacleDef& o, int) { return o.points; };
  t.contains = [](const ObstacleDef&, const Eigen::Vector2d&) { return false; };
  t.example = [] {
    ObstacleDef o;
    o.shape = "polyline";
    o.points = {{-0.5, 0.0}, {0.0, 0.4}, {0.5, 0.0}};
    return o;
  };
  return t;
}

}  // namespace carry::obstacles
