#include "obstacles/range_sensor.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>

#include "obstacles/obstacle_fixtures.h"
#include "obstacles/ray_cast.h"

namespace carry::obstacles {

namespace {

// The fixture children that stop rays whose boxes meet the ring's box: one broadphase query
// per robot, so the cost of a ring does not grow with the size of the world. Obstacles
// always; with occlusion the team too, but for the robot's own disc. Box2D's tree is
// queried directly (b2World::QueryAABB reports fixtures through a virtual call per proxy,
// and a chain once per child that meets the box); a child whose box misses the ring's
// cannot meet a ray, so the readings are the same.
struct InReach {
  const b2BroadPhase* broadphase = nullptr;
  std::vector<std::pair<b2Fixture*, int>>* found = nullptr;  // fixture and child index
  std::uint16_t categories = kObstacleCategory;
  const b2Fixture* own = nullptr;
  bool QueryCallback(int proxy_id) {
    const auto* proxy = static_cast<const b2FixtureProxy*>(broadphase->GetUserData(proxy_id));
    b2Fixture* f = proxy->fixture;
    if ((f->GetFilterData().categoryBits & categories) != 0 && f != own) found->emplace_back(f, proxy->childIndex);
    return true;
  }
};

// atan2 within 2e-6 rad (a minimax polynomial, checked against std::atan2 on 2e7 points):
// the rays a shape may meet are widened by kAngleSlack, so a faster angle changes no reading.
double rough_atan2(double y, double x) {
  const double ax = std::abs(x), ay = std::abs(y), big = std::max(ax, ay);
  if (big == 0.0) return 0.0;
  const double a = std::min(ax, ay) / big, s = a * a;
  double r = a * (0.99997726 + s * (-0.33262347 + s * (0.19354346 + s * (-0.11643287 + s * (0.05265332 + s * -0.01172120)))));
  if (ay > ax) r = 0.5 * M_PI - r;
  if (x < 0.0) r = M_PI - r;
  return y < 0.0 ? -r : r;
}
constexpr double kAngleSlack = 1e-5;  // [rad]

// At least asin(x), and within 0.01 % of it up to x = 1/2: asin's series
// x + x^3/6 + 3x^5/40 + 15x^7/336 + ... has positive terms whose tail from x^5 is below
// 0.0885 x^5 there. Cheaper than std::asin for the far shapes, which are most of them.
double asin_at_least(double x) {
  if (x > 0.5) return std::asin(x);
  const double x2 = x * x;
  return x * (1.0 + x2 * (1.0 / 6.0 + 0.09 * x2));
}

// a in (-pi, pi] (a heading may have turned many times).
double wrapped(double a) {
  if (std::abs(a) > 5.0 * M_PI) a = std::remainder(a, 2.0 * M_PI);
  while (a > M_PI) a -= 2.0 * M_PI;
  while (a <= -M_PI) a += 2.0 * M_PI;
  return a;
}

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
    reaches_.push_back(float(def.range) * b2Vec2(float(directions_.back().x()), float(directions_.back().y())));
  }
  const double step = (full ? 2.0 * M_PI : fov) / def.rays;
  per_step_ = 1.0 / step;
  first_angle_ = full ? 0.0 : -0.5 * fov + 0.5 * step;
}

// The rays of the ring whose directions lie within [from, to] [rad, from the ring's turn,
// to - from < 2 pi]: rays first..first+count-1, wrapping round from the last ray to the first.
RangeSensor::Span RangeSensor::rays_between(double from, double to) const {
  const int n = static_cast<int>(directions_.size());
  const double per_step = per_step_;  // the ends are widened: a rounding here moves no ray out
  const double mid = 0.5 * (from + to), half = 0.5 * (to - from);
  if (!(std::isfinite(mid) && half < M_PI)) return {0, n};  // not an angle we can narrow: every ray
  const double rel = wrapped(mid) - first_angle_;
  if (def_.fov_deg >= 360.0) {
    // Both ends within (-n, n), the first at most n / 2: ceil and floor by truncation.
    const double x_lo = (rel - half) * per_step, x_hi = (rel + half) * per_step;
    int lo = static_cast<int>(x_lo), hi = static_cast<int>(x_hi);
    lo += lo < x_lo, hi -= hi > x_hi;
    if (hi < lo) return {0, 0};  // between two rays
    if (hi - lo + 1 >= n) return {0, n};
    return {lo < 0 ? lo + n : lo, hi - lo + 1};
  }
  // A narrow ring: the angles may meet it on either side of its back, a turn apart. Two
  // pieces can only be its two ends: one span wrapping round from the last ray to the first.
  int a[2], b[2], pieces = 0;
  for (double shift : {-2.0 * M_PI, 0.0, 2.0 * M_PI}) {
    const double lo = std::max(0.0, std::ceil((rel + shift - half) * per_step));
    const double hi = std::min(n - 1.0, std::floor((rel + shift + half) * per_step));
    if (lo <= hi && pieces < 2) a[pieces] = static_cast<int>(lo), b[pieces] = static_cast<int>(hi), ++pieces;
  }
  if (pieces == 0) return {0, 0};
  if (pieces == 1) return {a[0], b[0] - a[0] + 1};
  if (a[0] > a[1]) std::swap(a[0], a[1]), std::swap(b[0], b[1]);
  if (a[0] != 0 || b[1] != n - 1 || b[0] + 1 >= a[1]) return {0, n};  // not two ends: every ray, to be safe
  return {a[1], n - a[1] + b[0] + 1};
}

// The rays that may meet one child of a shape seen from `o` (world): those within the angle
// it subtends, widened by a millimetre and a float's rounding so that skipping the others
// cannot change a reading. A circle by its centre and radius; a polygon far away by the
// circle round it, a near one or an edge by its vertices; all rays when `o` is inside it or on it.
RangeSensor::Span RangeSensor::rays_meeting(const b2Shape& shape, const b2Transform& xf, int child,
                                            const Eigen::Vector2d& o, double turn) const {
  const int n = static_cast<int>(directions_.size());
  const double slack = 1e-3 + 1e-6 * (std::abs(o.x()) + std::abs(o.y()) + def_.range);
  const auto world = [&](const b2Vec2& p) {
    const b2Vec2 w = b2Mul(xf, p);
    return Eigen::Vector2d(w.x, w.y);
  };
  // By a circle round the shape; `near` within `near_within` of its radius.
  enum class Circle { out, near, rays };
  Span span{0, 0};
  const auto by_circle = [&](const b2Vec2& centre, double radius, double near_within) {
    const Eigen::Vector2d d = world(centre) - o;
    const double dist = d.norm(), reach = radius + slack;
    if (dist - reach > def_.range) return Circle::out;  // beyond every ray's end
    if (dist <= near_within * reach) return Circle::near;
    const double half = asin_at_least(reach / dist) + kAngleSlack, at = rough_atan2(d.y(), d.x()) - turn;
    span = rays_between(at - half, at + half);
    return Circle::rays;
  };
  if (shape.GetType() == b2Shape::e_circle) {
    const auto& circle = static_cast<const b2CircleShape&>(shape);
    const Circle c = by_circle(circle.m_p, circle.m_radius, 1.0);
    return c == Circle::out ? Span{0, 0} : c == Circle::near ? Span{0, n} : span;
  }
  if (shape.GetType() == b2Shape::e_polygon) {
    // A polygon away from the ring by the circle through its farthest vertex: one angle
    // instead of one per vertex, for a ray or two more to cast. Nearer than twice that
    // circle, where it would add many rays, by its vertices.
    const auto& poly = static_cast<const b2PolygonShape&>(shape);
    float r2 = 0.0f;
    for (int k = 0; k < poly.m_count; ++k) r2 = std::max(r2, (poly.m_vertices[k] - poly.m_centroid).LengthSquared());
    const Circle c = by_circle(poly.m_centroid, 1.0001 * std::sqrt(double(r2)), 2.0);
    if (c == Circle::out) return {0, 0};
    if (c == Circle::rays) return span;
  }
  b2Vec2 local[b2_maxPolygonVertices];
  int count = 0;
  if (shape.GetType() == b2Shape::e_polygon) {
    const auto& poly = static_cast<const b2PolygonShape&>(shape);
    if (poly.TestPoint(xf, b2Vec2(float(o.x()), float(o.y())))) return {0, n};
    count = poly.m_count;
    std::copy(poly.m_vertices, poly.m_vertices + count, local);
  } else if (shape.GetType() == b2Shape::e_edge) {
    const auto& edge = static_cast<const b2EdgeShape&>(shape);
    local[0] = edge.m_vertex1, local[1] = edge.m_vertex2, count = 2;
  } else {
    b2EdgeShape edge;
    static_cast<const b2ChainShape&>(shape).GetChildEdge(&edge, child);
    local[0] = edge.m_vertex1, local[1] = edge.m_vertex2, count = 2;
  }
  // o is outside the convex shape: its vertices lie within less than a half turn of the
  // direction to their mean, so their angles from it need no unwrapping.
  Eigen::Vector2d mean = Eigen::Vector2d::Zero(), v[b2_maxPolygonVertices];
  double len[b2_maxPolygonVertices], nearest = 1e300;
  for (int k = 0; k < count; ++k) v[k] = world(local[k]) - o, mean += v[k], len[k] = v[k].norm(), nearest = std::min(nearest, len[k]);
  mean /= count;
  const double dist = mean.norm();
  if (nearest - slack > def_.range) {
    // Every vertex out of reach, but a side may still pass near: out only if its bounding
    // circle is too.
    double r = 0.0;
    for (int k = 0; k < count; ++k) r = std::max(r, (v[k] - mean).norm());
    if (dist - r - slack > def_.range) return {0, 0};
  }
  if (dist <= slack) return {0, n};
  const double at = rough_atan2(mean.y(), mean.x());
  double from = 0.0, to = 0.0;
  for (int k = 0; k < count; ++k) {
    if (len[k] <= 2.0 * slack) return {0, n};  // o on a vertex, or nearly
    const double a = wrapped(rough_atan2(v[k].y(), v[k].x()) - at);
    const double widen = 1.05 * slack / len[k];  // >= asin(slack / len) while slack / len <= 1/2
    from = std::min(from, a - widen), to = std::max(to, a + widen);
  }
  if (to - from >= M_PI) return {0, n};  // o on an edge, or too near to tell
  return rays_between(at - turn + from - kAngleSlack, at - turn + to + kAngleSlack);
}

void RangeSensor::sense(const b2World& world, const Eigen::Vector2d& origin, std::vector<RangeRay>& out, double turn,
                        const b2Fixture* own) {
  const int n = static_cast<int>(directions_.size());
  out.resize(n);
  const b2Vec2 o(float(origin.x()), float(origin.y()));
  InReach query;
  candidates_.clear();
  query.broadphase = &world.GetContactManager().m_broadPhase;
  query.found = &candidates_;
  if (def_.occlusion) query.categories = kObstacleCategory | kTeamCategory, query.own = own;
  b2AABB box;
  const float r = float(def_.range);
  box.lowerBound = o - b2Vec2(r, r);
  box.upperBound = o + b2Vec2(r, r);
  query.broadphase->Query(&query, box);
  nearest_.assign(n, 1.0f);  // a ray's nearest hit as a fraction of its length; 1: none (hits are < 1)
  const b2Vec2* reach = reaches_.data();
  if (turn == 0.0) {
    for (int j = 0; j < n; ++j) out[j].direction = directions_[j];
  } else {
    const double ct = std::cos(turn), st = std::sin(turn);
    turned_.resize(n);
    for (int j = 0; j < n; ++j) {
      const Eigen::Vector2d& u = directions_[j];
      out[j].direction = Eigen::Vector2d(ct * u.x() - st * u.y(), st * u.x() + ct * u.y());
      turned_[j] = r * b2Vec2(float(out[j].direction.x()), float(out[j].direction.y()));
    }
    reach = turned_.data();
  }
  // Each shape against the rays that can meet it, in the broadphase's order for every ray: a
  // ray's reading is the first of its nearest hits, exactly as when every ray tried every shape.
  // The rays each shape can meet are found first, then cast: the shapes' angles, a chain of
  // divisions and square roots each, then do not wait on the casts' branches.
  spans_.resize(candidates_.size());
  for (std::size_t c = 0; c < candidates_.size(); ++c) {
    const auto& [f, child] = candidates_[c];
    spans_[c] = rays_meeting(*f->GetShape(), f->GetBody()->GetTransform(), child, origin, turn);
  }
  for (std::size_t c = 0; c < candidates_.size(); ++c) {
    const auto& [f, child] = candidates_[c];
    const b2Shape& shape = *f->GetShape();
    const b2Transform& xf = f->GetBody()->GetTransform();
    const Span s = spans_[c];
    const auto each_ray = [&](auto&& cast) {  // a hit nearer than the ray's nearest so far is its nearest
      for (int k = 0; k < s.count; ++k) {
        const int j = s.first + k < n ? s.first + k : s.first + k - n;
        float fraction;
        if (cast(j, fraction) && fraction < nearest_[j]) nearest_[j] = fraction;
      }
    };
    if (shape.GetType() == b2Shape::e_polygon) {
      PolygonRays(static_cast<const b2PolygonShape&>(shape), xf, o).cast_span(reach, n, s.first, s.count, nearest_.data());
    } else if (shape.GetType() == b2Shape::e_circle) {
      const CircleRays circle(static_cast<const b2CircleShape&>(shape), xf, o);
      each_ray([&](int j, float& fraction) {
        const b2Vec2 d = (o + reach[j]) - o;  // as Box2D takes p2 - p1
        return circle.cast(d, b2Dot(d, d), nearest_[j], fraction);
      });
    } else {  // edges and chains: Box2D's own cast
      each_ray([&](int j, float& fraction) {
        b2RayCastInput in;
        in.p1 = o, in.p2 = o + reach[j], in.maxFraction = nearest_[j];
        b2RayCastOutput hit;
        if (!f->RayCast(&hit, in, child)) return false;
        fraction = hit.fraction;
        return true;
      });
    }
  }
  for (int j = 0; j < n; ++j) out[j].hit = nearest_[j] < 1.0f, out[j].distance = nearest_[j] * def_.range;  // 1: range
  if (def_.noise > 0.0)
    for (RangeRay& ray : out)
      if (ray.hit) ray.distance = std::clamp(ray.distance + def_.noise * normal(rng_), 0.0, def_.range);
}

}  // namespace carry::obstacles
