#pragma once
// The keys of the robots' sensors that are read from a block of their own,
// `sensing.<sensor>: {...}`, declared as a table like a law's (agents/parameters.h). The
// built-in "heading" (the robot's own compass) is entered when the registry is first used;
// a sensor defined outside carry registers its table with its implementation
// (sandbox/simulation/sensor.h, SensorRegistrar). The range scan keeps its keys at the top of
// `sensing:`, declared by range_ring_keys(), and the velocity sensor under `robots.velocity_sensor` (per robot overridable).

#include <string>
#include <vector>

#include "agents/parameters.h"
#include "obstacles/range_scan.h"

namespace carry::sandbox {

/// Registers (or replaces) the block `sensing.<name>` with its keys.
void register_sensor_keys(const std::string& name, agents::ParamTable table);
/// The keys of sensor `name`'s block; throws std::invalid_argument for an unknown name.
const agents::ParamTable& sensor_keys(const std::string& name);
/// Every sensor with a block, sorted.
std::vector<std::string> sensor_block_names();

/// The range ring's keys, at the top of `sensing:` (rays, range, noise, rate, occlusion,
/// fov_deg): read, written, documented and given units from this table like a block's; its
/// defaults are RangeSensorDef's.
const agents::ParamTable& range_ring_keys();
/// A ring's values as the table's parameters, and back.
agents::Params range_ring_params(const obstacles::RangeSensorDef& d);
obstacles::RangeSensorDef range_ring_def(const agents::Params& p);

/// The heading sensor's keys: `enabled` (on by default: today's ideal compass, the
/// reading the gap law's heading_hold needs).
const agents::ParamTable& heading_sensor_keys();

}  // namespace carry::sandbox
