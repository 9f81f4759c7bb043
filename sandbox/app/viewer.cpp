// The frame loop, the run and the drawing of a `carry view` session (viewer_session.h).

#include "sandbox/app/viewer_session.h"

#include <opencv2/imgproc.hpp>

#include <chrono>
#include <cmath>
#include <iostream>

#include "planning/planning_problem.h"
#include "sandbox/app/view_camera.h"
#include "sandbox/app/view_overlay.h"
#include "sandbox/app/live_values.h"
#include "sandbox/model/number_text.h"
#include "sandbox/run/route.h"
#include "sandbox/simulation/world.h"
#include "video/palette.h"

namespace carry::sandbox {

Viewer::Viewer(const Scenario& s, const ViewOptions& o)
    : o_(o), scenario_(s), window_("carry view", {o.width, o.height}, kPanelWidth) {
  ui_.speed = o.time_scale;
  ui_.save_path = o.save_path.empty() ? scenario_.name + "_edited.yaml" : o.save_path;
  if (scenario_.planner.enabled && scenario_.task.route.empty()) replan();
  restart();
  fit_camera();
  ui_.paused = o.start_paused;
  user_panned_ = o.has_center || o.scale > 0;  // a camera given on the command line stays put
}

int Viewer::run() {
  using clock = std::chrono::steady_clock;
  auto last = clock::now();
  const auto start = last;
  long frames = 0;
  while (window_.open()) {
    window_.begin_frame();
    follow_window_size();
    bool quit = false;
    for (const auto& key : window_.take_keys())
      if (!handle_key(key)) quit = true;
    if (quit) break;
    for (const auto& e : window_.take_mouse_events()) handle_mouse(e);
    const auto hover = window_.hover();
    ui_.hovered_robot = hover && dragging_ < 0 && !dragging_goal_ ? robot_at(renderer_->camera().to_world(*hover)) : -1;
    const auto now = clock::now();
    const double wall = std::min(0.1, std::chrono::duration<double>(now - last).count());
    last = now;
    if (!ui_.paused && frames > 0) advance(wall * ui_.speed);  // the first frame shows t = 0
    if (o_.pause_at > 0.0 && !ui_.paused && sim_->world().time() >= o_.pause_at - 1e-9 && !paused_at_) {
      ui_.paused = paused_at_ = true;
      status("paused at t = " + number_text(sim_->world().time()) + " s (--pause-at)");
    }
    if (sim_->finished() && !ui_.paused) {
      ui_.paused = true;
      status(sim_->goal_time() >= 0.0 ? "goal reached at t = " + number_text(sim_->goal_time()) + " s: r runs again"
                                      : "run ended at t = " + number_text(sim_->world().time()) + " s: r runs again");
    }
    draw();
    ui_.scale = renderer_->camera().scale();
    const bool was_paused = ui_.paused;
    const PanelRequests asked = panels_.draw(ui_, scenario_, *sim_, o_.width, o_.height);
    if (ui_.paused != was_paused) status(ui_.paused ? "paused" : "running");
    if (ui_.hovered_robot >= 0) panels_.robot_tooltip(*sim_, ui_.hovered_robot);
    window_.end_frame(frame_);
    if (recording_) recording_->add(frame_, sim_->world().time(), ui_.speed);
    if (o_.report_state) {
      std::vector<cv::Point> robots;
      for (int i = 0; i < sim_->world().robot_count(); ++i) robots.push_back(renderer_->camera().to_pixel(sim_->world().robot_position(i)));
      report_.frame(frames, status_, renderer_->hud_text(), entry_.active() ? entry_.text() : "", robots);
      report_.widgets(panels_.rects());
    }
    carry_out(asked);
    ++frames;
    if (o_.quit_after > 0 && std::chrono::duration<double>(now - start).count() > o_.quit_after) break;
  }
  if (o_.report_fps) {
    const double secs = std::chrono::duration<double>(clock::now() - start).count();
    std::cout << "drew " << frames << " frames in " << secs << " s: " << frames / secs << " frames per second\n";
  }
  stop_recording();
  if (o_.report_state) report_.exit_state(*sim_, status_);
  return 0;
}

void Viewer::restart() {
  loop_.reset();  // it refers to the simulation it steps
  sim_ = std::make_unique<Simulation>(scenario_);
  loop_ = std::make_unique<StepLoop>(*sim_);
  broken_ = false;
  if (recording_) recording_->restart_at(0.0);
  capture_ = std::make_unique<SceneCapture>(scenario_);
  video::RenderOptions r;
  r.size = {o_.width, o_.height};
  r.charts = ui_.charts;
  r.follow = ui_.follow;
  r.full_rays = ui_.rays == PanelState::Rays::Full;
  r.typical_force = typical_robot_force(scenario_);
  r.bottom_reserved = kStatusLineHeight;
  const Eigen::Vector2d c = renderer_ ? renderer_->camera().center() : Eigen::Vector2d(scenario_.payload.position);
  const double scale = renderer_ ? renderer_->camera().scale() : 50.0;
  renderer_ = std::make_unique<video::Renderer>(r, c, c, scenario_.simulation.duration,
                                                static_cast<int>(scenario_.robots.attach.size()));
  renderer_->set_camera(c, scale);
}

void Viewer::advance(double seconds) {
  if (broken_) return;  // nothing sensible to step until a reset
  long long steps = std::llround(seconds / scenario_.simulation.dt);
  if (o_.pause_at > 0.0 && !paused_at_)  // stop on the step of --pause-at, not past it
    steps = std::min(steps, std::max(0LL, std::llround((o_.pause_at - sim_->world().time()) / scenario_.simulation.dt)));
  const World& w = sim_->world();
  // The loop checks every step, as for carry run, so that the last frame drawn is finite.
  for (long long k = 0; k < steps; ++k)
    if (!loop_->step()) break;
  broken_ = loop_->info().diverged || loop_->info().welds_failed;
  if (broken_) {
    ui_.paused = true;
    status(std::string(loop_->info().diverged ? "diverged" : "welds torn") + " at t = " + number_text(w.time()) +
           " s, as carry run would report it: r resets");
  }
}

void Viewer::follow_window_size() {
  const cv::Size room = window_.scene_size();
  if (room == cv::Size(o_.width, o_.height)) return;
  o_.width = room.width, o_.height = room.height;  // what the next frames, a fit and a new recording use
  renderer_->set_size(room);
  status("view " + std::to_string(room.width) + " x " + std::to_string(room.height) + " px");
}

void Viewer::fit_camera() {
  const video::Camera fit = course_framing(scenario_, {o_.width, o_.height}, ui_.charts);
  renderer_->set_camera(o_.has_center ? o_.center : fit.center(), o_.scale > 0 ? o_.scale : fit.scale());
}

void Viewer::replan() {
  try {
    scenario_.task.route.clear();
    scenario_ = with_route(scenario_, plan_route(scenario_));
    status("planned " + std::to_string(scenario_.task.route.size() - 1) + " goal lines");
  } catch (const planning::PlanningError& e) {
    status(std::string("planning failed: ") + e.what());
  }
}

void Viewer::apply_obstacles() {
  sim_->world_mut().set_obstacles(scenario_.course.obstacles);
  capture_ = std::make_unique<SceneCapture>(scenario_);
}

// Unless the user panned or follows, the camera re-centres on the payload near the
// view's edge (the run would otherwise leave the window).
void Viewer::keep_payload_in_view() {
  if (ui_.follow || user_panned_) return;
  renderer_->set_camera(recentred(renderer_->camera(), sim_->world().com_position()), renderer_->camera().scale());
}

void Viewer::draw_world() {
  keep_payload_in_view();
  video::SceneView scene = (*capture_)(*sim_, ui_.selected_robot);
  scene.draw_rays = ui_.rays != PanelState::Rays::Off;
  renderer_->draw(scene, frame_);
  const video::Camera& cam = renderer_->camera();
  auto P = [&](const Eigen::Vector2d& w) {
    const cv::Point2d p = cam.to_pixel(w);
    return cv::Point(int(std::lround(p.x)), int(std::lround(p.y)));
  };
  const cv::Rect v = cam.viewport();
  if (scenario_.task.goal.enabled && dragging_goal_) {  // where the dragged goal goes (the renderer draws the run's)
    cv::Mat world = frame_(v);
    const cv::Point g = P(scenario_.task.goal.position) - v.tl();
    cv::circle(world, g, std::max(6, int(std::lround(scenario_.task.goal.tolerance * cam.scale()))),
               video::palette::kDesiredLine, 2, cv::LINE_AA);
    cv::drawMarker(world, g, video::palette::kDesiredLine, cv::MARKER_CROSS, 14, 2);
  }
}

void Viewer::draw() {
  const cv::Rect v = renderer_->camera().viewport();
  if (!broken_ || frame_.empty()) draw_world();  // a broken state is not drawn: the last frame stays
  const std::string line = entry_.active() ? "type NAME=VALUE, Enter applies, Esc cancels (" +
                                                 live_value_names(scenario_) + "):  " + entry_.text() + "_"
                                     : std::string(ui_.paused ? "PAUSED" : "running") + "  x" + number_text(ui_.speed) +
                           "  repulsive " + (scenario_.avoidance.enabled ? "on" : "off") + "  click adds " +
                           (ui_.add_box ? "box" : "circle") + "  |  " + status_ + "   (h: help)";
  draw_status_line(frame_, v, line);
}

int run_viewer(const Scenario& scenario, const ViewOptions& options) {
  const std::string problem = video::Window::display_problem();
  if (!problem.empty()) {
    std::cerr << "error: carry view needs a window: " << problem << "\n";
    return 1;
  }
  try {
    Viewer viewer(scenario, options);
    return viewer.run();
  } catch (const video::WindowError& e) {
    std::cerr << "error: carry view needs a window: " << e.what() << "\n";
    return 1;
  }
}

}  // namespace carry::sandbox
