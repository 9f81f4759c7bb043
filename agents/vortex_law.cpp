#include "agents/vortex_law.h"

#include <algorithm>
#include <cmath>


namespace carry::agents {

const ParamTable& VortexLaw::table() {
  static const ParamTable t = [] {
    ParamTable t = FirasGains::table();
    t.push_back({"tangential", "", ParamRange::non_negative(), {1.0}, "tangential over radial magnitude"});
    return t;
  }();
  return t;
}

void VortexLaw::set_params(const Params& params) {
  firas_ = FirasGains::from(params);
  tangential_ = params.number("tangential");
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
    if (!r.hit || r.distance > firas_.influence) continue;
    const double magnitude = firas_magnitude(r.distance, firas_);
    const double ahead = std::max(0.0, r.direction.dot(d));
    tangent += magnitude * ahead * Eigen::Vector2d(-r.direction.y(), r.direction.x());
  }
  tangent *= side_ * tangential_ / static_cast<double>(readings.size());
  c.force = repulsive_force(readings, firas_) + tangent;
  if (firas_.max_force > 0.0 && c.force.norm() > firas_.max_force) c.force *= firas_.max_force / c.force.norm();
  c.near = obstacle_within_influence(readings, firas_);
  c.mode = !c.near ? Free : side_ > 0.0 ? Left : Right;
  return c;
}

}  // namespace carry::agents
