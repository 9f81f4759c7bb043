#include "obstacles/range_sensor.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>

#include "obstacles/obstacle_fixtures.h"

namespace carry::obstacles {

namespace {

// The fixtures that stop rays whose boxes meet the ring's box: one broadphase query
// per robot, so the cost of a ring does not grow with the size of the world. Obstacles
// always; with occlusion the team too, but for the robot's own disc.
class InReach : public b2QueryCallback {
 public:
  std::vector<std::pair<b2Fixture*, int>>* found = nullptr;  // fixture and child index
  std::uint16_t categories = kObstacleCategory;
  const b2Fixture* own = nullptr;
  bool ReportFixture(b2Fixture* f) override {
    if ((f->GetFilterData().categoryBits & categories) != 0 && f != own)
      for (int c = 0; c < f->GetShape()->GetChildCount(); ++c) found->emplace_back(f, c);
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

// a in (-pi, pi], for |a| < 5 pi.
double wrapped(double a) {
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
  }
  step_ = (full ? 2.0 * M_PI : fov) / def.rays;
  first_angle_ = full ? 0.0 : -0.5 * fov + 0.5 * step_;
}

// The rays of the ring whose directions lie within [from, to] [rad, from the ring's turn,
// to - from < 2 pi]: rays first..first+count-1, wrapping round from the last ray to the first.
RangeSensor::Span RangeSensor::rays_between(double from, double to) const {
  const int n = static_cast<int>(directions_.size());
  const double per_step = 1.0 / step_;  // the ends are widened: a rounding here moves no ray out
  const double mid = 0.5 * (from + to), half = 0.5 * (to - from);
  const double rel = wrapped(mid) - first_angle_;
  if (def_.fov_deg >= 360.0) {
    const double lo = std::ceil((rel - half) * per_step), hi = std::floor((rel + half) * per_step);
    if (hi < lo) return {0, 0};  // between two rays
    if (hi - lo + 1 >= n) return {0, n};
    return {((static_cast<int>(lo) % n) + n) % n, static_cast<int>(hi - lo) + 1};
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
// cannot change a reading. A circle by its centre and radius; a polygon or an edge by its
// vertices, all rays when `o` is inside it or on it.
RangeSensor::Span RangeSensor::rays_meeting(const b2Shape& shape, const b2Transform& xf, int child,
                                            const Eigen::Vector2d& o, double turn) const {
  const int n = static_cast<int>(directions_.size());
  const double slack = 1e-3 + 1e-6 * (std::abs(o.x()) + std::abs(o.y()) + def_.range);
  const auto world = [&](const b2Vec2& p) {
    const b2Vec2 w = b2Mul(xf, p);
    return Eigen::Vector2d(w.x, w.y);
  };
  if (shape.GetType() == b2Shape::e_circle) {
    const Eigen::Vector2d d = world(static_cast<const b2CircleShape&>(shape).m_p) - o;
    const double dist = d.norm(), reach = shape.m_radius + slack;
    if (dist - reach > def_.range) return {0, 0};  // beyond every ray's end
    if (dist <= reach) return {0, n};              // around the ring's origin
    const double half = std::asin(reach / dist) + kAngleSlack, at = rough_atan2(d.y(), d.x()) - turn;
    return rays_between(at - half, at + half);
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
  query.found = &candidates_;
  if (def_.occlusion) query.categories = kObstacleCategory | kTeamCategory, query.own = own;
  const double ct = std::cos(turn), st = std::sin(turn);
  b2AABB box;
  const float r = float(def_.range);
  box.lowerBound = o - b2Vec2(r, r);
  box.upperBound = o + b2Vec2(r, r);
  world.QueryAABB(&query, box);
  ends_.resize(n);
  nearest_.assign(n, 1.0f);  // a ray's nearest hit as a fraction of its length; 1: none (hits are < 1)
  for (int j = 0; j < n; ++j) {
    RangeRay& ray = out[j];
    const Eigen::Vector2d& u = directions_[j];
    ray.direction = turn == 0.0 ? u : Eigen::Vector2d(ct * u.x() - st * u.y(), st * u.x() + ct * u.y());
    ends_[j] = o + r * b2Vec2(float(ray.direction.x()), float(ray.direction.y()));
  }
  // Each shape against the rays that can meet it, in the broadphase's order for every ray: a
  // ray's reading is the first of its nearest hits, exactly as when every ray tried every shape.
  for (const auto& [f, child] : candidates_) {
    const Span s = rays_meeting(*f->GetShape(), f->GetBody()->GetTransform(), child, origin, turn);
    for (int k = 0; k < s.count; ++k) {
      const int j = s.first + k < n ? s.first + k : s.first + k - n;
      b2RayCastInput in;
      in.p1 = o;
      in.p2 = ends_[j];
      in.maxFraction = nearest_[j];
      b2RayCastOutput hit;
      if (f->RayCast(&hit, in, child) && hit.fraction < nearest_[j]) nearest_[j] = hit.fraction;
    }
  }
  for (int j = 0; j < n; ++j) {
    RangeRay& ray = out[j];
    ray.hit = nearest_[j] < 1.0f;
    ray.distance = ray.hit ? nearest_[j] * def_.range : def_.range;
    if (ray.hit && def_.noise > 0.0) ray.distance = std::clamp(ray.distance + def_.noise * normal(rng_), 0.0, def_.range);
  }
}

}  // namespace carry::obstacles
