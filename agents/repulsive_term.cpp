#include "agents/repulsive_term.h"

#include <algorithm>
#include <cmath>

namespace carry::agents {

namespace {
constexpr double kMinDistance = 1e-3;  // [m] FIRAS is singular at 0; a robot touching sees 1 mm
}

ParamTable FirasGains::table() {
  return {{"gain", "N m^2", ParamRange::positive(), {0.02}, "eta of the FIRAS potential"},
          {"influence", "m", ParamRange::positive(), {0.8}, "rho_0: points farther than this push nothing", true},
          {"max_force", "N", ParamRange::non_negative(), {0.0}, "cap on the avoidance force; 0 for none"}};
}

FirasGains FirasGains::from(const Params& p) {
  return {p.number("gain"), p.number("influence"), p.number("max_force")};
}

const ParamTable& FirasLaw::table() {
  static const ParamTable t = FirasGains::table();
  return t;
}

double firas_magnitude(double distance, const FirasGains& g) {
  const double rho = std::max(distance, kMinDistance);
  return g.gain * (1.0 / rho - 1.0 / g.influence) / (rho * rho);
}

Eigen::Vector2d repulsive_force(const std::vector<RangeReading>& readings, const FirasGains& g) {
  Eigen::Vector2d f = Eigen::Vector2d::Zero();
  if (readings.empty()) return f;
  for (const auto& r : readings) {
    if (!r.hit || r.distance > g.influence) continue;
    f -= firas_magnitude(r.distance, g) * r.direction;
  }
  f /= static_cast<double>(readings.size());
  if (g.max_force > 0.0 && f.norm() > g.max_force) f *= g.max_force / f.norm();
  return f;
}

AvoidanceCommand FirasLaw::act(const AvoidanceInput& in) {
  AvoidanceCommand c;
  c.target_velocity = in.target_velocity;
  c.force = repulsive_force(*in.readings, gains_);
  c.near = obstacle_within_influence(*in.readings, gains_);
  c.mode = c.near ? 1 : 0;
  return c;
}

bool obstacle_within_influence(const std::vector<RangeReading>& readings, const FirasGains& g) {
  for (const auto& r : readings)
    if (r.hit && r.distance <= g.influence) return true;
  return false;
}

}  // namespace carry::agents
