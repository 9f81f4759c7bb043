#include "agents/repulsive_term.h"

#include <algorithm>

namespace carry::agents {

namespace {
constexpr double kMinDistance = 1e-3;  // [m] FIRAS is singular at 0; a robot touching sees 1 mm
}

Eigen::Vector2d repulsive_force(const std::vector<RangeReading>& readings, const AvoidanceGains& g) {
  Eigen::Vector2d f = Eigen::Vector2d::Zero();
  if (!g.enabled || readings.empty()) return f;
  for (const auto& r : readings) {
    if (!r.hit || r.distance > g.influence) continue;
    const double rho = std::max(r.distance, kMinDistance);
    f -= g.gain * (1.0 / rho - 1.0 / g.influence) / (rho * rho) * r.direction;
  }
  f /= static_cast<double>(readings.size());
  if (g.max_force > 0.0 && f.norm() > g.max_force) f *= g.max_force / f.norm();
  return f;
}

bool obstacle_within_influence(const std::vector<RangeReading>& readings, const AvoidanceGains& g) {
  for (const auto& r : readings)
    if (r.hit && r.distance <= g.influence) return true;
  return false;
}

}  // namespace carry::agents
