#pragma once
// The robots' sensors in a scenario file: the velocity sensor (`robots.velocity_sensor`, and
// per robot in `robots.overrides`) and the `sensing` section (the range scan's keys and the
// other sensors' blocks, sensor_keys.h).

#include "sandbox/model/scenario.h"
#include "sandbox/model/yaml_reader.h"

namespace carry::sandbox {

/// A velocity_sensor block over `d` (the team's, for an override); finished here.
VelocitySensorDef read_velocity_sensor(Section sec, VelocitySensorDef d);

/// The sensing section, finished here. The range scan is on with avoidance, or when the
/// section gives its keys (or none: `sensing: {}`).
void read_sensing(Section sec, bool avoidance, SensingDef& d);

}  // namespace carry::sandbox
