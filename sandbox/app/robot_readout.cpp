#include "sandbox/app/robot_readout.h"

#include <algorithm>
#include <cmath>

#include "sandbox/model/number_text.h"
#include "sandbox/simulation/world.h"

namespace carry::sandbox {

std::vector<std::string> robot_lines(const Simulation& sim, int i) {
  std::vector<std::string> out;
  if (i < 0 || i >= sim.robot_count()) return out;
  const auto& agent = sim.agents()[i];
  const auto& m = sim.measurement(i);
  const World& w = sim.world();
  out.push_back("robot " + std::to_string(i + 1) + (w.attached(i) ? "" : " (detached)") +
                (sim.robot_failed(i) ? " (failed)" : ""));
  if (sim.scenario().avoidance.enabled) out.push_back(std::string("mode: ") + agent.avoidance_mode_name() + (agent.frozen() ? ", frozen" : ""));
  out.push_back("force u_i: " + vector_text(w.robot_force(i), "N"));
  out.push_back("reads its velocity: " + vector_text(m.velocity, "m/s"));
  if (m.has_heading) out.push_back("reads its heading: " + formatted("%.2f deg", m.heading * 180.0 / M_PI));
  if (!m.ranges.empty()) {
    int hits = 0;
    double nearest = INFINITY;
    for (const auto& r : m.ranges)
      if (r.hit) ++hits, nearest = std::min(nearest, r.distance);
    out.push_back("scan: " + std::to_string(hits) + " of " + std::to_string(m.ranges.size()) + " rays hit" +
                  (hits ? ", nearest " + formatted("%.3f m", nearest) : "") + ", " + formatted("%.2f s old", m.range_age));
  }
  const Eigen::Vector4d e = agent.estimates();
  out.push_back("estimates [m^, a_fx^, a_fy^, a_v^]:");
  out.push_back("  [" + number_text(e(0)) + ", " + number_text(e(1)) + ", " + number_text(e(2)) + ", " + number_text(e(3)) + "]");
  out.push_back("error integral: " + vector_text(agent.error_integral(), "m"));
  return out;
}

}  // namespace carry::sandbox
