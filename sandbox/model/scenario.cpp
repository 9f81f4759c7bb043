#include "sandbox/model/scenario.h"

#include <cmath>
#include <sstream>

#include "agents/avoidance_law.h"

#include "sandbox/model/perimeter.h"
#include "sandbox/model/sensor_keys.h"

namespace carry::sandbox {

RobotsDef default_robots() {
  RobotsDef r;
  const Eigen::Vector2d size = PayloadDef{}.size;
  const int n = kPaperTeamSize;
  r.attach = even_placement(size, n, 0.5 * perimeter_length(size) / n);
  return r;
}

double system_mass(const PayloadDef& p, const RobotsDef& r) {
  double m = p.mass;
  for (std::size_t i = 0; i < r.attach.size(); ++i) m += r.mass_of(i);
  return m;
}

Eigen::Vector2d system_com_local(const PayloadDef& p, const RobotsDef& r) {
  Eigen::Vector2d c = Eigen::Vector2d::Zero();  // the payload's own centre is the origin
  for (std::size_t i = 0; i < r.attach.size(); ++i) c += r.mass_of(i) * r.attach[i];
  return c / system_mass(p, r);
}

agents::AgentConfig agent_config(const Scenario& s, int robot) {
  agents::AgentConfig c;
  c.gains = robot < 0 ? s.controller.gains : robot_hardware(s.team, s.controller.gains, robot).gains;
  c.task.v_des = s.task.v_des;
  c.task.profile = s.task.profile;
  c.task.heading = Eigen::Vector2d(std::cos(s.task.heading), std::sin(s.task.heading));
  c.avoidance = s.avoidance;
  c.avoidance.self_filter = s.sensing.enabled && s.sensing.sensor.occlusion;  // its scan sees its own team
  c.avoidance.self_tolerance = 0.03 + 5.0 * s.sensing.sensor.noise;
  for (std::size_t i = 0; i + 1 < s.task.route.size(); ++i) {
    const Eigen::Vector2d d = s.task.route[i + 1] - s.task.route[i];
    if (d.norm() > 1e-9) c.task.route.push_back({d.normalized(), d.norm()});
  }
  c.task.corner = s.planner.corner;
  return c;
}

agents::Params SensingDef::block(const std::string& name) const {
  const auto it = blocks.find(name);
  return it != blocks.end() ? it->second : agents::Params(sensor_keys(name));
}

double avoidance_reach(const Scenario& s) {
  if (!s.avoidance.enabled) return 0.0;
  return agents::sensing_reach(agents::avoidance_law_table(s.avoidance.law), agents::avoidance_law_params(s.avoidance));
}

std::string avoidance_keys_error(const Scenario& s) {
  if (!s.avoidance.enabled) return "";
  try {
    agents::make_avoidance_law(s.avoidance);
  } catch (const std::invalid_argument& e) {  // keys that contradict each other
    return "the avoidance law " + s.avoidance.law + ": " + e.what();
  }
  return "";
}

std::string compass_error(const Scenario& s) {
  if (!s.avoidance.enabled || s.sensing.block("heading").flag("enabled")) return "";
  if (!agents::make_avoidance_law(s.avoidance)->uses_compass()) return "";
  return "the avoidance law " + s.avoidance.law + ", as its block sets it, reads the robot's own compass, and " +
         "sensing.heading.enabled is false: enable the compass or set the law's heading_hold to 0";
}

std::string sensing_reach_error(const Scenario& s) {
  const double reach = avoidance_reach(s);
  if (reach <= s.sensing.sensor.range) return "";
  std::ostringstream msg;
  msg << "the avoidance law " << s.avoidance.law << " reaches " << reach << " m, beyond sensing.range ("
      << s.sensing.sensor.range << " m): farther points are never sensed";
  return msg.str();
}

}  // namespace carry::sandbox
