#include "sandbox/app/course_edits.h"

#include <algorithm>
#include <exception>

#include "agents/avoidance_law.h"
#include "agents/control_law.h"
#include "sandbox/model/scenario_loader.h"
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

std::string file_problem(const Scenario& s) {
  try {
    Scenario file = s;
    file.task.route.clear();  // as save_edited writes it
    parse_scenario(scenario_yaml(file), "the window");
    return "";
  } catch (const std::exception& e) {
    return e.what();
  }
}

std::string edit_problem(const Scenario& before, const Scenario& after) {
  const std::string why = file_problem(after);
  return why.empty() || why == file_problem(before) ? "" : why;
}

bool restarts_run(const Scenario& a, const Scenario& b) {
  const auto differs = [](const agents::ParamTable& table, const agents::Params& x, const agents::Params& y) {
    for (const auto& spec : table)
      if (!spec.live && x.has(spec.key) && y.has(spec.key) && x.values(spec.key) != y.values(spec.key)) return true;
    return false;
  };
  if (a.controller.gains.law == b.controller.gains.law &&
      differs(agents::control_law_table(a.controller.gains.law), a.controller.gains.params, b.controller.gains.params))
    return true;
  const auto pa = a.avoidance.laws.find(a.avoidance.law), pb = b.avoidance.laws.find(b.avoidance.law);
  return a.avoidance.law == b.avoidance.law && pa != a.avoidance.laws.end() && pb != b.avoidance.laws.end() &&
         differs(agents::avoidance_law_table(a.avoidance.law), pa->second, pb->second);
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
