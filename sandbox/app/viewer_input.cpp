// The keys, the mouse over the scene and the `e` entry of a `carry view` session.

#include "sandbox/app/viewer_session.h"

#include <algorithm>
#include <cmath>

#include "sandbox/app/course_edits.h"
#include "sandbox/app/live_values.h"
#include "sandbox/model/number_text.h"
#include "sandbox/simulation/world.h"

namespace carry::sandbox {

bool Viewer::handle_key(const video::KeyPress& key) {
  using Kind = video::KeyPress::Kind;
  const char k = key.kind == Kind::Character ? key.character : 0;
  if (entry_.active()) return type_entry(key), true;
  if (k == 'e') return entry_.start(), true;
  if (k == 'q' || key.kind == Kind::Escape) return false;
  if (k == ' ') ui_.paused = !ui_.paused, status(ui_.paused ? "paused" : "running");
  else if (k == '.' || k == 'n') step_once();
  else if (k == 'r') reset();
  else if (k == '+' || k == '=') ui_.speed = std::min(1000.0, ui_.speed * 2), status("speed x" + number_text(ui_.speed));
  else if (k == '-') ui_.speed = std::max(0.125, ui_.speed / 2), status("speed x" + number_text(ui_.speed));
  else if (k == 'f') ui_.follow = !ui_.follow;
  else if (k == 'z') zoom(1.25);
  else if (k == 'x') zoom(0.8);
  else if (k == 'g') ui_.charts = !ui_.charts;
  else if (k == 'v') cycle_rays();
  else if (k == 'h') ui_.help = !ui_.help, ui_.help_changed = true;
  else if (k == 'b') ui_.add_box = true, status("clicks add boxes");
  else if (k == 'c') ui_.add_box = false, status("clicks add circles");
  else if (k == 'a') toggle_avoidance();
  else if (k == 'd' || key.kind == Kind::Delete) delete_at(mouse_world_);
  else if (k == 's') save();
  else if (k == 'm') recording_ ? stop_recording() : start_recording();
  else if (key.kind == Kind::Left) pan({-60, 0});
  else if (key.kind == Kind::Right) pan({60, 0});
  else if (key.kind == Kind::Up) pan({0, -60});
  else if (key.kind == Kind::Down) pan({0, 60});
  return true;
}

void Viewer::handle_mouse(const video::MouseEvent& e) {
  const Eigen::Vector2d w = renderer_->camera().to_world(e.position);
  mouse_world_ = w;
  using Kind = video::MouseEvent::Kind;
  switch (e.kind) {
    case Kind::LeftDown:
      press_ = e.position;
      moved_ = false;
      dragging_goal_ = scenario_.task.goal.enabled && (w - scenario_.task.goal.position).norm() <= goal_grab_radius();
      dragging_ = dragging_goal_ ? -1 : sim_->world().obstacle_at(w);
      pressed_robot_ = dragging_goal_ || dragging_ >= 0 ? -1 : robot_at(w);
      drag_from_ = w;
      if (dragging_ >= 0) before_drag_ = scenario_;
      break;
    case Kind::Move:
      if (e.left_held) {
        if (std::abs(e.position.x - press_.x) + std::abs(e.position.y - press_.y) > 3) moved_ = true;
        if (dragging_goal_) scenario_.task.goal.position = w;
        else if (dragging_ >= 0) move_obstacle(dragging_, w - drag_from_), drag_from_ = w;
      } else if (e.right_held) {
        pan({double(panning_from_.x - e.position.x), double(panning_from_.y - e.position.y)});
        panning_from_ = e.position;
      }
      break;
    case Kind::LeftUp:
      if (dragging_goal_) {
        dragging_goal_ = false;
        if (scenario_.planner.enabled) replan();
        restart();
        status("goal moved: run restarted");
      } else if (pressed_robot_ >= 0 && !moved_) {
        ui_.selected_robot = pressed_robot_;
        status("robot " + std::to_string(pressed_robot_ + 1) + " picked: its readings in the Robot panel");
      } else if (dragging_ < 0 && !moved_) {
        add_obstacle(w);
      } else if (dragging_ >= 0) {
        // Dropped where a file would not have it (over the team's start): back where it was.
        if (const std::string why = edit_problem(before_drag_, scenario_); !why.empty()) {
          scenario_ = before_drag_;
          apply_obstacles();
          status("refused: " + why);
        } else {
          status("obstacle moved");
        }
      }
      dragging_ = pressed_robot_ = -1;
      break;
    case Kind::RightDown:
      panning_from_ = e.position;
      if (sim_->world().obstacle_at(w) >= 0) delete_at(w);
      break;
    case Kind::Wheel:
      zoom(e.wheel > 0 ? 1.25 : 0.8);
      break;
    default:
      break;
  }
}

void Viewer::type_entry(const video::KeyPress& key) {
  using Kind = video::KeyPress::Kind;
  switch (entry_.key(key.kind == Kind::Escape, key.kind == Kind::Character, key.character)) {
    case TextEntry::Outcome::Cancelled: return status("entry cancelled");
    case TextEntry::Outcome::Entered: return apply_entry(entry_.text());
    case TextEntry::Outcome::Typing: return;
  }
}

void Viewer::apply_entry(const std::string& text) {
  Scenario edited = scenario_;
  if (const std::string why = set_live_value(edited, text); !why.empty()) return status(why);
  apply_live(edited, text + " (typed)");
}

// The robot under a scene point: within its disc, or 8 px of it when drawn small.
int Viewer::robot_at(const Eigen::Vector2d& w) const {
  const double reach = std::max(scenario_.robots.radius, 8.0 / renderer_->camera().scale());
  int best = -1;
  double best_d = reach;
  for (int i = 0; i < sim_->world().robot_count(); ++i) {
    const double d = (sim_->world().robot_position(i) - w).norm();
    if (d <= best_d) best = i, best_d = d;
  }
  return best;
}

void Viewer::zoom(double f) { renderer_->set_camera(renderer_->camera().center(), renderer_->camera().scale() * f); }

void Viewer::pan(const Eigen::Vector2d& pixels) {
  user_panned_ = true;
  const auto& c = renderer_->camera();
  renderer_->set_camera(c.center() + Eigen::Vector2d(pixels.x(), -pixels.y()) / c.scale(), c.scale());
}

double Viewer::goal_grab_radius() const { return std::max(scenario_.task.goal.tolerance, 12.0 / renderer_->camera().scale()); }

void Viewer::cycle_rays() {
  using Rays = PanelState::Rays;
  ui_.rays = ui_.rays == Rays::Hits ? Rays::Full : ui_.rays == Rays::Full ? Rays::Off : Rays::Hits;
  status(ui_.rays == Rays::Hits ? "rays: hit points" : ui_.rays == Rays::Full ? "rays: in full" : "rays: off");
}

}  // namespace carry::sandbox
