#include "agents/repulsive_term.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <string>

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

FirasLaw::FirasLaw(const AvoidanceGains& g) : gains_(g) {
  const auto bad = [](const char* what, double v) {
    return std::invalid_argument(std::string("avoidance law firas: ") + what + ", got " + std::to_string(v));
  };
  if (!(std::isfinite(g.gain) && g.gain > 0.0)) throw bad("gain must be finite and > 0", g.gain);
  if (!(std::isfinite(g.influence) && g.influence > 0.0)) throw bad("influence must be finite and > 0", g.influence);
  if (!(std::isfinite(g.max_force) && g.max_force >= 0.0)) throw bad("max_force must be >= 0", g.max_force);
}

Eigen::Vector2d FirasLaw::force(const std::vector<RangeReading>& readings) { return repulsive_force(readings, gains_); }

bool FirasLaw::near(const std::vector<RangeReading>& readings) const {
  return obstacle_within_influence(readings, gains_);
}

bool obstacle_within_influence(const std::vector<RangeReading>& readings, const AvoidanceGains& g) {
  for (const auto& r : readings)
    if (r.hit && r.distance <= g.influence) return true;
  return false;
}

}  // namespace carry::agents
