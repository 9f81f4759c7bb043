#include "agents/repulsive_term.h"

#include <algorithm>
#include <cmath>
#include <string>

#include "agents/checks.h"

namespace carry::agents {

namespace {
constexpr double kMinDistance = 1e-3;  // [m] FIRAS is singular at 0; a robot touching sees 1 mm
}

double firas_magnitude(double distance, const AvoidanceGains& g) {
  const double rho = std::max(distance, kMinDistance);
  return g.gain * (1.0 / rho - 1.0 / g.influence) / (rho * rho);
}

Eigen::Vector2d repulsive_force(const std::vector<RangeReading>& readings, const AvoidanceGains& g) {
  Eigen::Vector2d f = Eigen::Vector2d::Zero();
  if (!g.enabled || readings.empty()) return f;
  for (const auto& r : readings) {
    if (!r.hit || r.distance > g.influence) continue;
    f -= firas_magnitude(r.distance, g) * r.direction;
  }
  f /= static_cast<double>(readings.size());
  if (g.max_force > 0.0 && f.norm() > g.max_force) f *= g.max_force / f.norm();
  return f;
}

void check_firas_gains(const AvoidanceGains& g) {
  const std::string who = "avoidance law " + g.law;
  detail::require(std::isfinite(g.gain) && g.gain > 0.0, who.c_str(), "gain must be finite and > 0", g.gain);
  detail::require(std::isfinite(g.influence) && g.influence > 0.0, who.c_str(), "influence must be finite and > 0",
                  g.influence);
  detail::require(std::isfinite(g.max_force) && g.max_force >= 0.0, who.c_str(), "max_force must be >= 0",
                  g.max_force);
}

FirasLaw::FirasLaw(const AvoidanceGains& g) : gains_(g) { check_firas_gains(g); }

AvoidanceCommand FirasLaw::act(const AvoidanceInput& in) {
  AvoidanceCommand c;
  c.target_velocity = in.target_velocity;
  c.force = repulsive_force(*in.readings, gains_);
  c.near = obstacle_within_influence(*in.readings, gains_);
  c.mode = c.near ? 1 : 0;
  return c;
}

bool obstacle_within_influence(const std::vector<RangeReading>& readings, const AvoidanceGains& g) {
  for (const auto& r : readings)
    if (r.hit && r.distance <= g.influence) return true;
  return false;
}

}  // namespace carry::agents
