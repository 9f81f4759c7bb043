#include "sandbox/model/sensor_keys.h"

#include <map>
#include <stdexcept>

namespace carry::sandbox {

namespace {

std::map<std::string, agents::ParamTable>& tables() {
  static std::map<std::string, agents::ParamTable> t = {{"heading", heading_sensor_keys()}};
  return t;
}

}  // namespace

const agents::ParamTable& range_ring_keys() {
  using agents::ParamKind;
  using agents::ParamRange;
  static const obstacles::RangeSensorDef d;
  static const agents::ParamTable t = {
      {"rays", "", {1.0, 360.0}, {double(d.rays)}, "rays, evenly spaced over fov_deg; a full ring's first along world +x", false,
       false, ParamKind::Integer},
      {"range", "m", ParamRange::positive(), {d.range}, "ray length", false, false},
      {"noise", "m", ParamRange::non_negative(), {d.noise},
       "standard deviation of Gaussian noise on hit distances, each robot from its own stream of the seed", false, false},
      {"rate", "Hz", {0.0, 1000.0}, {d.rate},
       "scans per second, the latest held between scans (its age given to the law); 0: a scan every control tick",
       false, false},
      {"occlusion", "", {0.0, 1.0}, {d.occlusion ? 1.0 : 0.0},
       "rays stop at the payload and the teammates too (not at the robot itself); each robot drops the readings "
       "within the footprint it assumes",
       false, false, ParamKind::Boolean},
      {"fov_deg", "deg", {0.0, 360.0, true, false}, {d.fov_deg},
       "the ring's width; narrower, centred outward from the payload's centre through the robot", false, false}};
  return t;
}

agents::Params range_ring_params(const obstacles::RangeSensorDef& d) {
  agents::Params p(range_ring_keys());
  p.set("rays", d.rays);
  p.set("range", d.range);
  p.set("noise", d.noise);
  p.set("rate", d.rate);
  p.set("occlusion", d.occlusion ? 1.0 : 0.0);
  p.set("fov_deg", d.fov_deg);
  return p;
}

obstacles::RangeSensorDef range_ring_def(const agents::Params& p) {
  obstacles::RangeSensorDef d;
  d.rays = static_cast<int>(p.number("rays"));
  d.range = p.number("range");
  d.noise = p.number("noise");
  d.rate = p.number("rate");
  d.occlusion = p.flag("occlusion");
  d.fov_deg = p.number("fov_deg");
  return d;
}

const agents::ParamTable& heading_sensor_keys() {
  static const agents::ParamTable t = {
      {"enabled", "", {0.0, 1.0}, {1.0},
       "each robot reads its own body's angle (the payload's in rigid mode), its range ring turned by the error",
       false, false, agents::ParamKind::Boolean},
      {"noise_deg", "deg", agents::ParamRange::non_negative(), {0.0}, "white noise of each reading, standard deviation",
       false, false},
      {"bias_deg", "deg", agents::ParamRange::non_negative(), {0.0},
       "spread of each robot's constant offset, drawn once per robot", false, false},
      {"drift_deg", "deg/sqrt(s)", agents::ParamRange::non_negative(), {0.0},
       "random walk of the offset: its standard deviation grows as drift_deg sqrt(t)", false, false}};
  return t;
}

void register_sensor_keys(const std::string& name, agents::ParamTable table) {
  if (name.empty()) throw std::invalid_argument("registering a sensor's keys needs a name");
  tables()[name] = std::move(table);
}

const agents::ParamTable& sensor_keys(const std::string& name) {
  const auto it = tables().find(name);
  if (it == tables().end()) throw std::invalid_argument("no sensor '" + name + "'");
  return it->second;
}

std::vector<std::string> sensor_block_names() {
  std::vector<std::string> n;
  for (const auto& [name, t] : tables()) n.push_back(name);
  return n;
}

}  // namespace carry::sandbox
