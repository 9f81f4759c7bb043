#include "sandbox/app/view_panels.h"

#include <imgui.h>

#include <algorithm>
#include <cfloat>
#include <cmath>
#include <cstdio>

#include "agents/avoidance_law.h"
#include "agents/control_law.h"
#include "agents/safety_filter.h"
#include "sandbox/app/course_edits.h"
#include "sandbox/app/robot_readout.h"
#include "sandbox/model/number_text.h"
#include "sandbox/model/sensor_keys.h"
#include "sandbox/simulation/world.h"

namespace carry::sandbox {

namespace {

// A value is shown with up to ten significant digits: the file's value as written
// (0.2 shows 0.2), never rounded to the widget's precision when it is changed.
constexpr const char* kValueFormat = "%.10g";
constexpr ImGuiSliderFlags kDragFlags = ImGuiSliderFlags_NoRoundToFormat;

}  // namespace

// What one frame's panels read and fill.
struct Panels::Frame {
  PanelState& state;
  const Scenario& scenario;
  const Simulation& sim;
  PanelRequests out;
  // A change: the scenario copied once, changed, handed back with what changed.
  Scenario& edit(const std::string& what) {
    if (!out.edited) out.edited = scenario;
    out.what = what;
    return *out.edited;
  }
};

bool Panels::header(const char* title, const std::string& name) {
  const bool open = ImGui::CollapsingHeader(title);
  note(name);
  return open;
}

void Panels::note(const std::string& name) {
  if (!ImGui::IsItemVisible()) return void(rects_.erase(name));
  const ImVec2 a = ImGui::GetItemRectMin(), b = ImGui::GetItemRectMax();
  rects_[name] = cv::Rect(cv::Point(int(a.x), int(a.y)), cv::Point(int(b.x), int(b.y)));
}

// Numbers drag (left-right) or are typed (double-click, or Ctrl-click, then Enter). A
// drag commits as it goes; typing only on Enter or leaving the box, so that the run never
// sees the half-typed "0." of "0.35".
bool Panels::edit_param(const std::string& id, const agents::ParamSpec& spec, agents::Params& params, bool restarts) {
  const std::vector<double> current = params.has(spec.key) ? params.values(spec.key) : spec.value;
  const auto pending = typing_.find(id);
  std::vector<double> v = pending != typing_.end() ? pending->second : current;
  const std::string label = spec.key + (spec.unit.empty() ? "" : " [" + spec.unit + "]") + (restarts ? " *" : "");
  ImGui::PushID(id.c_str());
  bool changed = false, now = false;  // now: commit at once (a switch, a drag)
  if (spec.kind == agents::ParamKind::Boolean) {
    bool b = v[0] != 0.0;
    if (ImGui::Checkbox(label.c_str(), &b)) v[0] = b ? 1.0 : 0.0, changed = now = true;
  } else {
    const double lo = std::isfinite(spec.range.lo) ? spec.range.lo : -DBL_MAX;
    const double hi = std::isfinite(spec.range.hi) ? spec.range.hi : DBL_MAX;
    const bool whole = spec.kind == agents::ParamKind::Integer;
    const float speed = whole ? 0.2f : float(std::max(1e-4, 0.005 * std::abs(v[0])));
    ImGui::SetNextItemWidth(spec.size() > 1 ? 230.0f : 130.0f);
    changed = ImGui::DragScalarN(label.c_str(), ImGuiDataType_Double, v.data(), int(v.size()), speed, &lo, &hi,
                                 whole ? "%.0f" : kValueFormat, kDragFlags);
    if (whole)
      for (double& x : v) x = std::round(x);
    now = changed && ImGui::IsMouseDown(ImGuiMouseButton_Left);
  }
  note(id);
  if (ImGui::IsItemHovered())
    ImGui::SetTooltip("%s\nallowed: %s%s", spec.doc.c_str(), spec.range.describe().c_str(),
                      restarts ? "\n* changing it restarts the run" : "");
  const bool commit = now || ImGui::IsItemDeactivatedAfterEdit();
  if (ImGui::IsItemActive()) typing_[id] = v;
  else typing_.erase(id);
  ImGui::PopID();
  if (!commit || v == current) return false;
  params.set(spec.key, v);
  return true;
}

PanelRequests Panels::draw(PanelState& state, const Scenario& scenario, const Simulation& sim, int left, int height) {
  Frame f{state, scenario, sim, {}};
  refresh_readouts(f);
  rects_.clear();  // only what this frame draws
  ImGui::SetNextWindowPos(ImVec2(float(left), 0.0f));
  ImGui::SetNextWindowSize(ImVec2(float(kPanelWidth), float(height)));
  ImGui::Begin("carry view", nullptr,
               ImGuiWindowFlags_NoMove | ImGuiWindowFlags_NoResize | ImGuiWindowFlags_NoCollapse |
                   ImGuiWindowFlags_NoSavedSettings);
  ImGui::PushItemWidth(130.0f);
  run_panel(f);
  scenario_panel(f);
  sensors_panel(f);
  floor_panel(f);
  obstacles_panel(f);
  camera_panel(f);
  robot_panel(f);
  help_panel(f);
  ImGui::PopItemWidth();
  ImGui::End();
  return std::move(f.out);
}

void Panels::refresh_readouts(const Frame& f) {
  const auto now = std::chrono::steady_clock::now();
  const bool due = now - readouts_.at >= std::chrono::milliseconds(100);
  if (!due && !f.state.paused && readouts_.robot == f.state.selected_robot) return;
  readouts_.at = now;
  readouts_.robot = f.state.selected_robot;
  readouts_.clock = formatted("t = %.2f s of ", f.sim.time()) + formatted("%g s", f.scenario.simulation.duration);
  readouts_.robot_lines = robot_lines(f.sim, f.state.selected_robot);
}

void Panels::run_panel(Frame& f) {
  ImGui::SetNextItemOpen(true, ImGuiCond_Once);
  if (!header("Run", "panel.run")) return;
  ImGui::TextUnformatted(readouts_.clock.c_str());
  note("run.clock");
  if (ImGui::Button(f.state.paused ? "Play" : "Pause", ImVec2(60, 0))) f.state.paused = !f.state.paused;
  note("run.play");
  ImGui::SameLine();
  if (ImGui::Button("Step")) f.out.step = true;
  note("run.step");
  ImGui::SameLine();
  if (ImGui::Button("Reset")) f.out.reset = true;
  note("run.reset");
  ImGui::SameLine();
  if (ImGui::Button(f.state.recording ? "Stop MP4" : "Record")) f.out.record = true;
  note("run.record");
  double speed = f.state.speed;
  const double lo = 0.125, hi = 1000.0;
  if (ImGui::SliderScalar("speed [x real time]", ImGuiDataType_Double, &speed, &lo, &hi, "%.4g",
                          ImGuiSliderFlags_Logarithmic | kDragFlags))
    f.state.speed = std::clamp(speed, lo, hi);
  note("run.speed");
  char path[512];
  std::snprintf(path, sizeof path, "%s", f.state.save_path.c_str());
  if (ImGui::InputText("##save_path", path, sizeof path)) f.state.save_path = path;
  note("run.save_path");
  ImGui::SameLine();
  if (ImGui::Button("Save")) f.out.save = true;
  note("run.save");
}

void Panels::scenario_panel(Frame& f) {
  ImGui::SetNextItemOpen(true, ImGuiCond_Once);
  if (!header("Scenario", "panel.scenario")) return;
  const Scenario& s = f.scenario;
  {
    const agents::ParamSpec spec{"v_des", "m/s", agents::ParamRange::positive(), {s.task.v_des}, "desired speed of the payload, eq. (3)"};
    agents::Params p({spec});
    if (edit_param("task.v_des", spec, p)) f.edit("v_des = " + agents::value_text(p.number("v_des"))).task.v_des = p.number("v_des");
  }

  // The control law: a combo of every registered law, then its table.
  const auto laws = agents::control_law_names();
  if (ImGui::BeginCombo("control law", s.controller.gains.law.c_str())) {
    for (const auto& name : laws) {
      if (ImGui::Selectable(name.c_str(), name == s.controller.gains.law) && name != s.controller.gains.law) {
        Scenario& e = f.edit("control law " + name);
        e.controller.gains.law = name;
        e.controller.gains.params = agents::Params(agents::control_law_table(name));
      }
      note("controller.law." + name);
    }
    ImGui::EndCombo();
  }
  note("controller.law");
  {
    agents::Params p = s.controller.gains.params;
    for (const auto& spec : agents::control_law_table(s.controller.gains.law))
      if (edit_param("controller." + spec.key, spec, p, !spec.live)) {
        Scenario& e = f.edit(spec.key + " = " + agents::value_text(p.values(spec.key).front()));
        e.controller.gains.params = p;
      }
  }

  ImGui::Separator();
  bool on = s.avoidance.enabled;
  if (ImGui::Checkbox("local avoidance", &on)) {
    Scenario& e = f.edit("");
    f.out.what = toggle_avoidance(e);
  }
  note("avoidance.enabled");
  const auto names = agents::avoidance_law_names();
  if (ImGui::BeginCombo("avoidance law", s.avoidance.law.c_str())) {
    for (const auto& name : names) {
      if (ImGui::Selectable(name.c_str(), name == s.avoidance.law) && name != s.avoidance.law) {
        Scenario& e = f.edit("avoidance law " + name);
        e.avoidance.law = name;
        if (e.avoidance.enabled) e.sensing.sensor.range = std::max(e.sensing.sensor.range, avoidance_reach(e));
      }
      note("avoidance.law." + name);
    }
    ImGui::EndCombo();
  }
  note("avoidance.law");
  {
    const auto found = s.avoidance.laws.find(s.avoidance.law);
    agents::Params p = found != s.avoidance.laws.end() ? found->second : agents::Params();
    for (const auto& spec : agents::avoidance_law_table(s.avoidance.law))
      if (edit_param("avoidance." + s.avoidance.law + "." + spec.key, spec, p, !spec.live)) {
        Scenario& e = f.edit(spec.key + " = " + agents::value_text(p.values(spec.key).front()));
        e.avoidance.laws[s.avoidance.law] = p;
        if (spec.within_sensing) e.sensing.sensor.range = std::max(e.sensing.sensor.range, avoidance_reach(e));
      }
  }
  int windup = s.avoidance.windup == agents::Windup::Freeze ? 1 : 0;
  if (ImGui::Combo("windup", &windup, "none\0freeze\0"))
    f.edit(std::string("windup ") + (windup ? "freeze" : "none")).avoidance.windup =
        windup ? agents::Windup::Freeze : agents::Windup::None;
  note("avoidance.windup");
  if (ImGui::TreeNode("safety filter")) {
    agents::Params p = s.avoidance.safety;
    for (const auto& spec : agents::safety_filter_table())
      if (edit_param("avoidance.safety." + spec.key, spec, p))
        f.edit("safety " + spec.key + " = " + agents::value_text(p.values(spec.key).front())).avoidance.safety = p;
    ImGui::TreePop();
  }
  ImGui::TextDisabled("* restarts the run; hover a value for its meaning");
}

void Panels::sensors_panel(Frame& f) {
  if (!header("Sensors", "panel.sensors")) return;
  const Scenario& s = f.scenario;
  bool on = s.sensing.enabled;
  if (ImGui::Checkbox("range ring", &on)) f.edit(on ? "range ring on" : "range ring off").sensing.enabled = on;
  note("sensing.enabled");
  agents::Params ring = range_ring_params(s.sensing.sensor);
  for (const auto& spec : range_ring_keys())
    if (edit_param("sensing." + spec.key, spec, ring))
      f.edit("sensing " + spec.key + " = " + agents::value_text(ring.values(spec.key).front())).sensing.sensor =
          range_ring_def(ring);
  for (const auto& name : sensor_block_names()) {
    if (!ImGui::TreeNode(name.c_str())) continue;
    agents::Params p = s.sensing.block(name);
    for (const auto& spec : sensor_keys(name))
      if (edit_param("sensing." + name + "." + spec.key, spec, p))
        f.edit("sensing " + name + " " + spec.key + " = " + agents::value_text(p.values(spec.key).front()))
            .sensing.blocks[name] = p;
    ImGui::TreePop();
  }
}

void Panels::floor_panel(Frame& f) {
  if (!header("Floor", "panel.floor")) return;
  const Scenario& s = f.scenario;
  const agents::ParamTable floor = {{"mu_f", "", agents::ParamRange::non_negative(), {s.floor.mu_f}, "Coulomb friction coefficient, eq. (1)"},
                                    {"mu_v", "N s/m", agents::ParamRange::non_negative(), {s.floor.mu_v}, "viscous friction coefficient, eq. (1)"}};
  agents::Params p(floor);
  for (const auto& spec : floor)
    if (edit_param("floor." + spec.key, spec, p)) {
      Scenario& e = f.edit(spec.key + " = " + agents::value_text(p.number(spec.key)));
      e.floor.mu_f = p.number("mu_f");
      e.floor.mu_v = p.number("mu_v");
    }
  if (!s.floor.patches.empty()) ImGui::TextDisabled("%zu friction patches (as in the file)", s.floor.patches.size());
}

void Panels::obstacles_panel(Frame& f) {
  if (!header("Obstacles", "panel.obstacles")) return;
  int kind = f.state.add_box ? 1 : 0;
  ImGui::TextUnformatted("a click on the floor adds a");
  ImGui::SameLine();
  if (ImGui::RadioButton("circle", &kind, 0)) f.state.add_box = false;
  note("obstacles.circle");
  ImGui::SameLine();
  if (ImGui::RadioButton("box", &kind, 1)) f.state.add_box = true;
  note("obstacles.box");
  if (ImGui::Button("add one at the view's centre")) f.out.add_obstacle = true;
  note("obstacles.add");
  ImGui::TextDisabled("drag one in the scene to move it; right-click deletes");
  const auto& obs = f.scenario.course.obstacles;
  if (ImGui::BeginTable("obstacles", 3, ImGuiTableFlags_ScrollY | ImGuiTableFlags_RowBg,
                        ImVec2(0.0f, std::min(200.0f, 24.0f * float(obs.size() + 1))))) {
    for (int i = 0; i < static_cast<int>(obs.size()); ++i) {
      const auto& o = obs[i];
      ImGui::TableNextRow();
      ImGui::TableNextColumn();
      ImGui::Text("%d %s", i + 1, o.shape.c_str());
      ImGui::TableNextColumn();
      Eigen::Vector2d lo, hi;
      obstacles::bounds(o, lo, hi);
      ImGui::TextUnformatted(vector_text(0.5 * (lo + hi), "m").c_str());
      ImGui::TableNextColumn();
      ImGui::PushID(i);
      if (ImGui::SmallButton("delete")) f.out.delete_obstacle = i;
      note("obstacles.delete." + std::to_string(i + 1));
      ImGui::PopID();
    }
    ImGui::EndTable();
  }
}

void Panels::camera_panel(Frame& f) {
  if (!header("Camera", "panel.camera")) return;
  ImGui::Checkbox("follow the payload", &f.state.follow);
  note("camera.follow");
  ImGui::SameLine();
  ImGui::Checkbox("charts", &f.state.charts);
  note("camera.charts");
  if (ImGui::Button("fit the course")) f.out.fit = true;
  note("camera.fit");
  ImGui::SameLine();
  if (ImGui::Button("zoom in")) f.out.zoom = 1.25;
  note("camera.zoom_in");
  ImGui::SameLine();
  if (ImGui::Button("zoom out")) f.out.zoom = 0.8;
  note("camera.zoom_out");
  ImGui::Text("%.4g px per metre", f.state.scale);
  int rays = static_cast<int>(f.state.rays);
  if (ImGui::Combo("rays", &rays, "off\0hit points\0in full\0")) f.state.rays = static_cast<PanelState::Rays>(rays);
  note("camera.rays");
}

void Panels::robot_tooltip(const Simulation& sim, int robot) const {
  const auto lines = robot_lines(sim, robot);
  if (lines.empty()) return;
  ImGui::BeginTooltip();
  for (const auto& l : lines) ImGui::TextUnformatted(l.c_str());
  ImGui::TextDisabled("click to keep it in the Robot panel");
  ImGui::EndTooltip();
}

void Panels::robot_panel(Frame& f) {
  const bool picked = f.state.selected_robot != shown_robot_ && f.state.selected_robot >= 0;
  shown_robot_ = f.state.selected_robot;
  if (picked) ImGui::SetNextItemOpen(true);
  if (!header("Robot", "panel.robot")) return;
  if (picked) ImGui::SetScrollHereY(0.0f);  // a robot just picked: its panel in view
  if (f.state.selected_robot < 0) return ImGui::TextDisabled("click a robot in the scene");
  for (const auto& l : readouts_.robot_lines) ImGui::TextUnformatted(l.c_str());
  if (ImGui::Button("let go of it")) f.state.selected_robot = -1;
  note("robot.deselect");
}

void Panels::help_panel(Frame& f) {
  const bool pressed = f.state.help_changed;
  if (pressed) ImGui::SetNextItemOpen(f.state.help), f.state.help_changed = false;
  f.state.help = header("Help (h)", "panel.help");
  if (pressed && f.state.help) ImGui::SetScrollHereY(0.0f);
  if (!f.state.help) return;
  if (ImGui::BeginTable("keys", 2, ImGuiTableFlags_RowBg)) {
    ImGui::TableSetupColumn("keys", ImGuiTableColumnFlags_WidthFixed, 140.0f);
    ImGui::TableSetupColumn("what", ImGuiTableColumnFlags_WidthStretch);
    for (const auto& [keys, what] : viewer_help()) {
      ImGui::TableNextRow();
      ImGui::TableNextColumn();
      ImGui::TextUnformatted(keys.c_str());
      ImGui::TableNextColumn();
      ImGui::TextUnformatted(what.c_str());
    }
    ImGui::EndTable();
    note("help.keys");
  }
}

}  // namespace carry::sandbox
