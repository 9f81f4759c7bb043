#include "agents/safety_filter.h"

#include <algorithm>
#include <cmath>
#include <limits>

namespace carry::agents {

namespace {

constexpr double kSlack = 1e-12;  // [m/s] a constraint met to rounding is met

bool meets(const std::vector<VelocityConstraint>& cs, const Eigen::Vector2d& v) {
  for (const auto& c : cs)
    if (c.u.dot(v) > c.bound + kSlack) return false;
  return true;
}

}  // namespace

std::vector<VelocityConstraint> safety_constraints(const std::vector<RangeReading>& readings,
                                                   const Eigen::Vector2d& wanted, double age, double speed,
                                                   const SafetyGains& g) {
  std::vector<VelocityConstraint> cs;
  double lowest = std::numeric_limits<double>::infinity();
  for (const auto& r : readings) {
    if (!r.hit) continue;
    cs.push_back({r.direction, g.rate * (r.distance - speed * std::max(0.0, age) - g.margin)});
    lowest = std::min(lowest, cs.back().bound);
  }
  // With every bound >= 0 zero is safe, so the nearest safe velocity lies within |wanted| of
  // wanted and |v| <= 2 |wanted|: a constraint whose bound is above that cannot bind.
  if (lowest >= 0.0) {
    const double reach = 2.0 * wanted.norm();
    cs.erase(std::remove_if(cs.begin(), cs.end(), [&](const VelocityConstraint& c) { return c.bound >= reach; }),
             cs.end());
  }
  return cs;
}

Eigen::Vector2d nearest_safe_velocity(const std::vector<VelocityConstraint>& cs, const Eigen::Vector2d& wanted) {
  if (meets(cs, wanted)) return wanted;
  // In the plane the nearest point of the feasible set lies on one constraint's line or at
  // the meeting of two: try each, keep the nearest that meets all.
  Eigen::Vector2d best = Eigen::Vector2d::Zero();
  double best_d = std::numeric_limits<double>::infinity();
  const auto consider = [&](const Eigen::Vector2d& v) {
    const double d = (v - wanted).squaredNorm();
    if (d < best_d && meets(cs, v)) best = v, best_d = d;
  };
  for (const auto& c : cs) consider(wanted - (c.u.dot(wanted) - c.bound) * c.u);  // |u| = 1
  for (std::size_t i = 0; i < cs.size(); ++i)
    for (std::size_t j = i + 1; j < cs.size(); ++j) {
      const Eigen::Vector2d &a = cs[i].u, &b = cs[j].u;
      const double det = a.x() * b.y() - a.y() * b.x();
      if (std::abs(det) < 1e-12) continue;  // parallel lines do not meet
      consider({(cs[i].bound * b.y() - cs[j].bound * a.y()) / det, (a.x() * cs[j].bound - b.x() * cs[i].bound) / det});
    }
  return best_d < std::numeric_limits<double>::infinity() ? best : Eigen::Vector2d::Zero();
}

Eigen::Vector2d safe_velocity(const std::vector<RangeReading>& readings, const Eigen::Vector2d& wanted, double age,
                              double speed, const SafetyGains& g) {
  return nearest_safe_velocity(safety_constraints(readings, wanted, age, speed, g), wanted);
}

}  // namespace carry::agents
