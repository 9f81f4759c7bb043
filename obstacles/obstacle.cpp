#include "obstacles/obstacle.h"

#include <algorithm>
#include <cmath>
#include <memory>

namespace carry::obstacles {

namespace {


b2Vec2 to_b2(const Eigen::Vector2d& v) { return b2Vec2(float(v.x()), float(v.y())); }

double cross(const Eigen::Vector2d& a, const Eigen::Vector2d& b) { return a.x() * b.y() - a.y() * b.x(); }

// The Box2D shapes of one obstacle, in world coordinates (static body at the origin).
std::vector<std::unique_ptr<b2Shape>> shapes_of(const ObstacleDef& o) {
  std::vector<std::unique_ptr<b2Shape>> out;
  switch (o.shape) {
    case Shape::Box: {
      auto s = std::make_unique<b2PolygonShape>();
      s->SetAsBox(float(o.size.x() / 2), float(o.size.y() / 2), to_b2(o.center), float(o.angle));
      out.push_back(std::move(s));
      break;
    }
    case Shape::Circle: {
      auto s = std::make_unique<b2CircleShape>();
      s->m_p = to_b2(o.center);
      s->m_radius = float(o.radius);
      out.push_back(std::move(s));
      break;
    }
    case Shape::Polygon: {
      auto s = std::make_unique<b2PolygonShape>();
      std::vector<b2Vec2> v;
      for (const auto& p : o.points) v.push_back(to_b2(p));
      s->Set(v.data(), int(v.size()));
      out.push_back(std::move(s));
      break;
    }
    case Shape::Wall:
    case Shape::Polyline:
      for (std::size_t i = 0; i + 1 < o.points.size(); ++i) {
        auto s = std::make_unique<b2EdgeShape>();
        s->SetTwoSided(to_b2(o.points[i]), to_b2(o.points[i + 1]));
        out.push_back(std::move(s));
      }
      break;
  }
  return out;
}

}  // namespace

const char* shape_name(Shape s) {
  switch (s) {
    case Shape::Box: return "box";
    case Shape::Circle: return "circle";
    case Shape::Polygon: return "polygon";
    case Shape::Wall: return "wall";
    case Shape::Polyline: return "polyline";
  }
  return "?";
}

bool is_closed(Shape s) { return s == Shape::Box || s == Shape::Circle || s == Shape::Polygon; }

std::string geometry_error(const ObstacleDef& o) {
  constexpr double kMin = 1e-3;        // [m] nothing thinner than a millimetre
  constexpr double kMinVertex = 5e-3;  // [m] Box2D welds polygon vertices closer than 2.5 mm
  const auto inside = [](const Eigen::Vector2d& p) {
    return std::isfinite(p.x()) && std::isfinite(p.y()) && std::abs(p.x()) <= kMaxCoordinate &&
           std::abs(p.y()) <= kMaxCoordinate;
  };
  const std::string outside = "coordinates must be finite and within +-1e5 m (Box2D works in float)";
  if (is_closed(o.shape) && o.shape != Shape::Polygon && !inside(o.center)) return "a centre's " + outside;
  for (const auto& p : o.points)
    if (!inside(p)) return "a point's " + outside;
  switch (o.shape) {
    case Shape::Box:
      if (!(o.size.x() > kMin && o.size.y() > kMin)) return "a box needs a size above 1 mm on both sides";
      if (!(o.size.x() <= kMaxCoordinate && o.size.y() <= kMaxCoordinate)) return "a box may be at most 1e5 m a side";
      if (!(std::abs(o.angle) <= 1e4)) return "a box's angle must be finite and within +-1e4 rad";
      return "";
    case Shape::Circle:
      if (!(o.radius > kMin)) return "a circle needs a radius above 1 mm";
      if (!(o.radius <= kMaxCoordinate)) return "a circle's radius may be at most 1e5 m";
      return "";
    case Shape::Polygon: {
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
      for (std::size_t i = 1; i + 1 < n; ++i)
        area += 0.5f * b2Cross(to_b2(o.points[i]) - s0, to_b2(o.points[i + 1]) - s0);
      if (!(std::abs(area) >= 1e-6f)) return "a polygon has no area (below 1 mm^2 in float)";
      return "";
    }
    case Shape::Wall:
      if (o.points.size() != 2) return "a wall needs exactly 2 points";
      if ((o.points[1] - o.points[0]).norm() < kMin) return "a wall is shorter than 1 mm";
      return "";
    case Shape::Polyline:
      if (o.points.size() < 2) return "a polyline needs at least 2 points";
      for (std::size_t i = 0; i + 1 < o.points.size(); ++i)
        if ((o.points[i + 1] - o.points[i]).norm() < kMin) return "a polyline has a segment shorter than 1 mm";
      return "";
  }
  return "unknown shape";
}

bool contains(const ObstacleDef& o, const Eigen::Vector2d& p) {
  switch (o.shape) {
    case Shape::Box: {
      const Eigen::Vector2d ex(std::cos(o.angle), std::sin(o.angle)), ey(-ex.y(), ex.x());
      const Eigen::Vector2d r = p - o.center;
      return std::abs(r.dot(ex)) <= 0.5 * o.size.x() && std::abs(r.dot(ey)) <= 0.5 * o.size.y();
    }
    case Shape::Circle: return (p - o.center).squaredNorm() <= o.radius * o.radius;
    case Shape::Polygon: {  // convex, either winding: p is on the same side of every edge
      int sign = 0;
      const std::size_t n = o.points.size();
      for (std::size_t k = 0; k < n; ++k) {
        const Eigen::Vector2d e = o.points[(k + 1) % n] - o.points[k], r = p - o.points[k];
        const double c = e.x() * r.y() - e.y() * r.x();
        if (c == 0.0) continue;
        const int s = c > 0 ? 1 : -1;
        if (sign != 0 && s != sign) return false;
        sign = s;
      }
      return true;
    }
    case Shape::Wall:
    case Shape::Polyline: return false;
  }
  return false;
}

std::vector<Eigen::Vector2d> outline(const ObstacleDef& o, int segments) {
  std::vector<Eigen::Vector2d> pts;
  switch (o.shape) {
    case Shape::Box: {
      const Eigen::Vector2d ex(std::cos(o.angle), std::sin(o.angle)), ey(-ex.y(), ex.x());
      const Eigen::Vector2d hx = 0.5 * o.size.x() * ex, hy = 0.5 * o.size.y() * ey;
      pts = {o.center - hx - hy, o.center + hx - hy, o.center + hx + hy, o.center - hx + hy};
      break;
    }
    case Shape::Circle:
      for (int k = 0; k < segments; ++k) {
        const double a = 2 * M_PI * k / segments;
        pts.push_back(o.center + o.radius * Eigen::Vector2d(std::cos(a), std::sin(a)));
      }
      break;
    default:
      pts = o.points;
  }
  return pts;
}

void bounds(const ObstacleDef& o, Eigen::Vector2d& lo, Eigen::Vector2d& hi) {
  if (o.shape == Shape::Circle) {
    lo = o.center - Eigen::Vector2d::Constant(o.radius);
    hi = o.center + Eigen::Vector2d::Constant(o.radius);
    return;
  }
  const auto pts = outline(o);
  lo = hi = pts.front();
  for (const auto& p : pts) lo = lo.cwiseMin(p), hi = hi.cwiseMax(p);
}

std::vector<b2Fixture*> add_fixtures(b2Body* body, const ObstacleDef& o, int index) {
  std::vector<b2Fixture*> out;
  for (const auto& shape : shapes_of(o)) {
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
  for (const auto& s : shapes_of(o))
    for (int c = 0; c < s->GetChildCount(); ++c)
      for (int d = 0; d < shape.GetChildCount(); ++d)
        if (b2TestOverlap(s.get(), c, &shape, d, identity, xf)) return true;
  return false;
}

}  // namespace carry::obstacles
