#include "agents/vortex_law.h"

#include <algorithm>
#include <cmath>

#include "agents/checks.h"
#include "agents/repulsive_term.h"

namespace carry::agents {

VortexLaw::VortexLaw(const AvoidanceGains& g) : gains_(g) {
  check_firas_gains(g);
  detail::require(std::isfinite(g.tangential) && g.tangential >= 0.0, "avoidance law vortex",
                  "tangential must be finite and >= 0", g.tangential);
}

const char* VortexLaw::mode_name(int mode) const {
  return mode == Left ? "left" : mode == Right ? "right" : "free";
}

AvoidanceCommand VortexLaw::act(const AvoidanceInput& in) {
  AvoidanceCommand c;
  c.target_velocity = in.target_velocity;
  if (in.line_offset > kBand) side_ = -1.0;  // left of the line: pass obstacles on the right, towards it
  if (in.line_offset < -kBand) side_ = 1.0;
  const auto& readings = *in.readings;
  if (readings.empty()) return c;
  const double v = in.target_velocity.norm();
  const Eigen::Vector2d d = v > 0.0 ? Eigen::Vector2d(in.target_velocity / v) : Eigen::Vector2d::Zero();
  Eigen::Vector2d tangent = Eigen::Vector2d::Zero();
  for (const auto& r : readings) {
    if (!r.hit || r.distance > gains_.influence) continue;
    const double magnitude = firas_magnitude(r.distance, gains_);
    const double ahead = std::max(0.0, r.direction.dot(d));
    tangent += magnitude * ahead * Eigen::Vector2d(-r.direction.y(), r.direction.x());
  }
  tangent *= side_ * gains_.tangential / static_cast<double>(readings.size());
  c.force = repulsive_force(readings, gains_) + tangent;
  if (gains_.max_force > 0.0 && c.force.norm() > gains_.max_force) c.force *= gains_.max_force / c.force.norm();
  c.near = obstacle_within_influence(readings, gains_);
  c.mode = !c.near ? Free : side_ > 0.0 ? Left : Right;
  return c;
}

}  // namespace carry::agents
