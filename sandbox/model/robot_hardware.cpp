#include "sandbox/model/robot_hardware.h"

#include <algorithm>

namespace carry::sandbox {

RobotHardwareDef robot_hardware(const TeamDef& team, const agents::ControllerGains& gains, int i) {
  RobotHardwareDef h;
  h.gains = gains;
  h.velocity_sensor = team.velocity_sensor;
  h.max_force = team.max_force;
  for (const auto& o : team.overrides) {
    if (o.robot != i) continue;
    if (o.gains) h.gains = *o.gains;
    if (o.max_force) h.max_force = *o.max_force;
    if (o.velocity_sensor) h.velocity_sensor = *o.velocity_sensor;
  }
  for (const auto& f : team.failures)
    if (std::find(f.robots.begin(), f.robots.end(), i) != f.robots.end()) h.failure = f;
  return h;
}

}  // namespace carry::sandbox
