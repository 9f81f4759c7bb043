// The gap law's geometry of the team's footprint (gap_law.h): the sensed points placed in the
// footprint's frame, how far the footprint moves along a heading before one of them enters it,
// and how much of the corridor ahead a robot sees past the payload. The law itself, its choice
// of heading from these, is gap_law.cpp.

#include <algorithm>
#include <cmath>
#include <limits>

#include "agents/gap_law.h"
#include "agents/rotated.h"

namespace carry::agents {

namespace {

constexpr int kCorridorAlong = 8, kCorridorAcross = 5;  // the corridor's grid of sampled points

}  // namespace

std::vector<Eigen::Vector2d> GapLaw::footprint_points(const std::vector<RangeReading>& readings, const Grasp& grasp) {
  std::vector<Eigen::Vector2d> points;
  footprint_points(readings, grasp, points);
  return points;
}

void GapLaw::footprint_points(const std::vector<RangeReading>& readings, const Grasp& grasp,
                              std::vector<Eigen::Vector2d>& points) {
  // In the footprint's frame at the start; a robot that does not know its grasp is its own footprint.
  const Eigen::Vector2d offset = grasp.known ? grasp.offset : Eigen::Vector2d::Zero();
  points.clear();
  const double c = std::cos(-grasp.angle), s = std::sin(-grasp.angle);
  for (const auto& r : readings)
    if (r.hit) points.push_back(rotated(offset + r.distance * r.direction, c, s));
}

Eigen::Vector2d GapLaw::footprint_extent(const Grasp& grasp, double clearance) {
  return (grasp.known ? grasp.half_extents : Eigen::Vector2d::Zero()) + Eigen::Vector2d::Constant(clearance);
}

double GapLaw::free_length(const std::vector<RangeReading>& readings, const Eigen::Vector2d& heading,
                           const Grasp& grasp, double clearance) {
  return free_length(footprint_points(readings, grasp), heading, grasp, clearance);
}

double GapLaw::free_length(const std::vector<Eigen::Vector2d>& points, const Eigen::Vector2d& heading,
                           const Grasp& grasp, double clearance) {
  return free_length_in_frame(points, rotated(heading, -grasp.angle), footprint_extent(grasp, clearance));
}

namespace {

// The footprint's reach from its centre along and across unit h: a point outside the
// corridor |q.n| <= across, or behind q.h < -along, never meets the box moving along h.
struct Reach {
  double along, across, hh;  // hh: |h|^2, the stop's distance being (q.h - p.h) / |h|^2 for the box's point p
};
Reach reach_of(const Eigen::Vector2d& h, const Eigen::Vector2d& extent) {
  return {extent.x() * std::abs(h.x()) + extent.y() * std::abs(h.y()),
          extent.x() * std::abs(h.y()) + extent.y() * std::abs(h.x()), h.squaredNorm()};
}

// A point outside these bounds by kCull, far beyond their rounding, cannot change a result:
// skipped, most of a ring's points cost two dot products instead of four divisions, and the
// same bits are returned (tests/agents/test_free_length_culling.cpp).
constexpr double kCull = 1e-6;  // [m]

// Whether q can stop the box before `limit` (the nearest stop so far): in the corridor,
// not wholly behind, not wholly beyond the limit.
bool may_stop(const Eigen::Vector2d& q, const Eigen::Vector2d& h, const Reach& r, double limit) {
  if (std::abs(q.y() * h.x() - q.x() * h.y()) > r.across + kCull) return false;
  const double along = q.x() * h.x() + q.y() * h.y();
  return !(along + r.along < -kCull || along - r.along > (limit + kCull) * r.hh);
}

constexpr double kAtOnce = -2.0;  // stop_at: q within the clearance, on the side h moves towards
constexpr double kBeside = -1.0;  // stop_at: q within the clearance, not on that side: no stop

// The distance the box moves along h before q enters it (slab method: where the ray from q
// along -h enters the box); +infinity when it never does; kAtOnce or kBeside when q is
// already within the clearance.
double stop_at(const Eigen::Vector2d& q, const Eigen::Vector2d& h, const Eigen::Vector2d& extent) {
  constexpr double kNever = std::numeric_limits<double>::infinity();
  double enter = -kNever, leave = kNever;
  for (int k = 0; k < 2; ++k) {
    const double dir = -h(k);
    if (std::abs(dir) < 1e-12) {
      if (std::abs(q(k)) > extent(k)) return kNever;
      continue;
    }
    const double a = (-extent(k) - q(k)) / dir, b = (extent(k) - q(k)) / dir;
    enter = std::max(enter, std::min(a, b));
    leave = std::min(leave, std::max(a, b));
  }
  if (enter > leave || leave < 0.0) return kNever;
  if (enter >= 0.0) return enter;
  // Already within the clearance: blocked only by a heading towards the nearest side.
  const int k = extent.x() - std::abs(q.x()) < extent.y() - std::abs(q.y()) ? 0 : 1;
  return h(k) * (q(k) > 0.0 ? 1.0 : -1.0) > 1e-9 ? kAtOnce : kBeside;
}

}  // namespace

double GapLaw::free_length_in_frame(const std::vector<Eigen::Vector2d>& points, const Eigen::Vector2d& h,
                                    const Eigen::Vector2d& extent) {
  const Reach r = reach_of(h, extent);
  double free = std::numeric_limits<double>::infinity();
  for (const Eigen::Vector2d& q : points) {
    if (!may_stop(q, h, r, free)) continue;
    const double at = stop_at(q, h, extent);
    if (at == kAtOnce) free = 0.0;
    else if (at >= 0.0) free = std::min(free, at);
  }
  return free;
}

bool GapLaw::free_at_least(const std::vector<Eigen::Vector2d>& points, const Eigen::Vector2d& h,
                           const Eigen::Vector2d& extent, double length) {
  // free_length_in_frame(...) >= length, stopping at the first point that stops the box short
  // of it, and never testing the points beyond it.
  const Reach r = reach_of(h, extent);
  for (const Eigen::Vector2d& q : points) {
    if (!may_stop(q, h, r, length)) continue;
    const double at = stop_at(q, h, extent);
    if (at == kAtOnce || (at >= 0.0 && at < length)) return false;
  }
  return true;
}

double GapLaw::corridor_visibility(const Eigen::Vector2d& heading, const Grasp& grasp, double clearance,
                                   double length) {
  if (!grasp.known) return 1.0;
  // In the footprint's frame: the payload's box at the origin, the robot at its grasp point.
  const Eigen::Vector2d e = grasp.half_extents, h = rotated(heading, -grasp.angle), n(-h.y(), h.x());
  // The robot holds the payload at its edge: its eye is where the ray from the centre through
  // its arm meets the box. With the grasp known only roughly (avoidance.grasp_error) the arm
  // and the box disagree; taken as they are, a front corner held 5 % inside a box assumed 5 %
  // large looked through the payload's front face, and every robot of a team deferred.
  const Eigen::Vector2d arm = rotated(grasp.offset, -grasp.angle);
  const double onto = std::min(std::abs(arm.x()) > 0.0 ? e.x() / std::abs(arm.x()) : INFINITY,
                               std::abs(arm.y()) > 0.0 ? e.y() / std::abs(arm.y()) : INFINITY);
  const Eigen::Vector2d eye = std::isfinite(onto) ? Eigen::Vector2d(onto * arm) : arm;
  const double front = std::abs(e.x() * h.x()) + std::abs(e.y() * h.y());  // the box's leading face along h
  const double half = std::abs(e.x() * n.x()) + std::abs(e.y() * n.y()) + clearance;
  // The robot sits on the box's side: a sight line that only grazes the box is not hidden.
  const Eigen::Vector2d inner = (e - Eigen::Vector2d::Constant(0.01)).cwiseMax(0.0);
  int seen = 0;
  for (int i = 0; i < kCorridorAlong; ++i)
    for (int j = 0; j < kCorridorAcross; ++j) {
      const double s = front + clearance + length * (i + 0.5) / kCorridorAlong;
      const double t = half * (2.0 * j / (kCorridorAcross - 1) - 1.0);
      const Eigen::Vector2d q = s * h + t * n, dir = q - eye;
      // Does the segment eye -> q pass through the inner box? (slab method)
      double enter = 0.0, leave = 1.0;
      for (int k = 0; k < 2 && enter <= leave; ++k) {
        if (std::abs(dir(k)) < 1e-12) {
          if (std::abs(eye(k)) > inner(k)) enter = 2.0;
          continue;
        }
        const double a = (-inner(k) - eye(k)) / dir(k), b = (inner(k) - eye(k)) / dir(k);
        enter = std::max(enter, std::min(a, b));
        leave = std::min(leave, std::max(a, b));
      }
      if (enter > leave) ++seen;
    }
  return static_cast<double>(seen) / (kCorridorAlong * kCorridorAcross);
}

}  // namespace carry::agents
