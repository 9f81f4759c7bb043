// What a `carry view` session does when the user edits the course or the scenario, and
// what the panels asked for.

#include "sandbox/app/viewer_session.h"

#include "sandbox/app/course_edits.h"
#include "sandbox/model/number_text.h"
#include "sandbox/simulation/world.h"

namespace carry::sandbox {

void Viewer::add_obstacle(const Eigen::Vector2d& at) {
  Scenario edited = scenario_;
  edited.course.obstacles.push_back(new_obstacle(at, ui_.add_box, kNewObstacle));
  if (const std::string why = edit_problem(scenario_, edited); !why.empty()) return status("refused: " + why);
  scenario_ = edited;
  apply_obstacles();
  status(std::string("added a ") + (ui_.add_box ? "box" : "circle") + " at (" + number_text(at.x()) + ", " + number_text(at.y()) + ")");
}

void Viewer::move_obstacle(int i, const Eigen::Vector2d& by) {
  translate(scenario_.course.obstacles[i], by);
  apply_obstacles();
}

void Viewer::delete_at(const Eigen::Vector2d& at) {
  const int i = sim_->world().obstacle_at(at);
  if (i < 0) return status("no obstacle under the mouse");
  delete_obstacle(i);
}

void Viewer::delete_obstacle(int i) {
  scenario_.course.obstacles.erase(scenario_.course.obstacles.begin() + i);
  apply_obstacles();
  status("obstacle deleted");
}

void Viewer::toggle_avoidance() {
  status(sandbox::toggle_avoidance(scenario_));
  sim_->set_parameters(scenario_);
}

void Viewer::save() { status(save_edited(scenario_, ui_.save_path)); }  // the Run panel's path (--save's to start with)

void Viewer::start_recording() {
  const std::string prefix = o_.record_prefix.empty() ? scenario_.name + "_view" : o_.record_prefix;
  const std::string path = prefix + "_" + std::to_string(++recordings_) + ".mp4";
  status(ViewRecording::start(recording_, path, cv::Size(o_.width, o_.height), sim_->world().time(), ui_.speed));
}

void Viewer::stop_recording() {
  if (recording_) status(ViewRecording::stop(recording_));
}

// A live value changed (typed with e, or in a panel): the run goes on with it.
void Viewer::apply_live(const Scenario& edited, const std::string& what) {
  try {
    sim_->set_parameters(edited);  // checks the gains before they become the window's
    scenario_ = edited;
    status(what);
  } catch (const std::exception& e) {
    status(std::string("refused: ") + e.what());
  }
}

void Viewer::carry_out(const PanelRequests& asked) {
  if (asked.step) step_once();
  if (asked.reset) reset();
  if (asked.record) recording_ ? stop_recording() : start_recording();
  if (asked.save) save();
  if (asked.fit) user_panned_ = false, fit_camera();
  if (asked.zoom != 1.0) zoom(asked.zoom);
  if (asked.add_obstacle) add_obstacle(renderer_->camera().center());
  if (asked.delete_obstacle >= 0) delete_obstacle(asked.delete_obstacle);
  if (asked.edited) apply_edit(*asked.edited, asked.what);
  ui_.recording = recording_ != nullptr;
  // What the keys and the panels switched: the renderer takes it, the status line says it.
  if (renderer_->options().follow != ui_.follow)
    renderer_->set_follow(ui_.follow), status(ui_.follow ? "camera follows" : "camera fixed");
  if (renderer_->options().charts != ui_.charts)
    renderer_->set_charts(ui_.charts), status(ui_.charts ? "charts on" : "charts off");
  renderer_->set_full_rays(ui_.rays == PanelState::Rays::Full);
}

// A scenario changed in a panel runs only if a file with it would load (the same checks,
// the same message); a value the law reads only at its start restarts the run.
void Viewer::apply_edit(const Scenario& edited, const std::string& what) {
  if (const std::string why = edit_problem(scenario_, edited); !why.empty()) return status("refused: " + why);
  if (restarts_run(scenario_, edited)) {
    scenario_ = edited;
    restart();
    return status(what + ": run restarted");
  }
  apply_live(edited, what);
}

void Viewer::step_once() { ui_.paused = true, advance(kStepSeconds), status("stepped 0.1 s"); }

void Viewer::reset() { restart(), ui_.paused = false, status("reset"); }

}  // namespace carry::sandbox
