#include "sandbox/app/course_edits.h"

#include <algorithm>
#include <exception>

#include "sandbox/model/scenario_writer.h"

namespace carry::sandbox {

obstacles::ObstacleDef new_obstacle(const Eigen::Vector2d& at, bool box, double size) {
  obstacles::ObstacleDef o;
  o.shape = box ? "box" : "circle";
  o.center = at;
  o.size = Eigen::Vector2d::Constant(size);
  o.radius = 0.5 * size;
  return o;
}

void translate(obstacles::ObstacleDef& o, const Eigen::Vector2d& by) {
  o.center += by;
  for (auto& p : o.points) p += by;
}

std::string toggle_avoidance(Scenario& s) {
  s.avoidance.enabled = !s.avoidance.enabled;
  if (s.avoidance.enabled && !s.sensing.enabled) {
    s.sensing.enabled = true;
    s.sensing.sensor.range = std::max(s.sensing.sensor.range, avoidance_reach(s));
  }
  return s.avoidance.enabled ? "repulsive term on" : "repulsive term off";
}

std::string save_edited(const Scenario& s, const std::string& path) {
  try {
    Scenario out = s;
    out.task.route.clear();  // planned again when it runs
    save_scenario(out, path);
    return "saved " + path;
  } catch (const std::exception& e) {
    return std::string("cannot save: ") + e.what();
  }
}

const std::vector<std::pair<std::string, std::string>>& viewer_help() {
  static const std::vector<std::pair<std::string, std::string>> help = {
    {"space", "pause / resume"},           {".", "single step (0.1 s)"},
    {"r", "reset the run"},                {"+  -", "faster / slower"},
    {"f", "follow camera on / off"},       {"z  x  wheel", "zoom in / out"},
    {"arrows  right-drag", "pan"},         {"g", "charts on / off"},
    {"v", "rays: hit points, in full, off"}, {"a", "local avoidance on / off"},
    {"b  c", "clicks add boxes / circles"}, {"left-click floor", "add an obstacle"},
    {"left-click robot", "pick it: readings, rays in full"}, {"hover robot", "its readings"},
    {"left-drag obstacle", "move it"},     {"d  Del  right-click", "delete the obstacle there"},
    {"left-drag green goal", "move it, plan again"}, {"m", "start / stop recording MP4"},
    {"s", "save the edited course"},       {"h", "this help"},
    {"q  Esc", "quit"},                    {"panels: drag a value", "change it live"},
    {"double-click a value", "type it exactly, Enter"},
    {"e", "type NAME=VALUE, Enter"},
};
  return help;
}

}  // namespace carry::sandbox
