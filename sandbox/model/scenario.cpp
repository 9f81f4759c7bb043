#include "sandbox/model/scenario.h"

#include <cmath>

#include "sandbox/model/perimeter.h"

namespace carry::sandbox {

RobotsDef default_robots() {
  RobotsDef r;
  const Eigen::Vector2d size = PayloadDef{}.size;
  const int n = kPaperTeamSize;
  r.attach = even_placement(size, n, 0.5 * perimeter_length(size) / n);
  return r;
}

double system_mass(const PayloadDef& p, const RobotsDef& r) {
  return p.mass + r.mass * static_cast<double>(r.attach.size());
}

Eigen::Vector2d system_com_local(const PayloadDef& p, const RobotsDef& r) {
  Eigen::Vector2d c = Eigen::Vector2d::Zero();  // the payload's own centre is the origin
  for (const auto& a : r.attach) c += r.mass * a;
  return c / system_mass(p, r);
}

agents::AgentConfig agent_config(const Scenario& s) {
  agents::AgentConfig c;
  c.gains = s.controller.gains;
  c.task.v_des = s.task.v_des;
  c.task.heading = Eigen::Vector2d(std::cos(s.task.heading), std::sin(s.task.heading));
  c.avoidance = s.avoidance;
  for (std::size_t i = 0; i + 1 < s.task.route.size(); ++i) {
    const Eigen::Vector2d d = s.task.route[i + 1] - s.task.route[i];
    if (d.norm() > 1e-9) c.task.route.push_back({d.normalized(), d.norm()});
  }
  c.task.corner = s.planner.corner;
  return c;
}

}  // namespace carry::sandbox
