#include "sandbox/app/viewer.h"

#include "sandbox/app/course_edits.h"
#include "sandbox/app/live_values.h"
#include "sandbox/app/view_camera.h"
#include "sandbox/app/view_overlay.h"
#include "sandbox/app/view_panels.h"
#include "sandbox/app/view_recording.h"
#include "sandbox/app/view_report.h"

#include <opencv2/imgproc.hpp>

#include <chrono>
#include <cmath>
#include <cstdio>
#include <iostream>
#include <memory>

#include "planning/planning_problem.h"
#include "sandbox/model/input_error.h"
#include "sandbox/model/number_text.h"
#include "sandbox/model/scenario_loader.h"
#include "sandbox/model/scenario_writer.h"
#include "sandbox/recording/scene_capture.h"
#include "sandbox/run/route.h"
#include "sandbox/run/step_loop.h"
#include "sandbox/simulation/simulation.h"
#include "sandbox/simulation/world.h"
#include "video/palette.h"
#include "video/renderer.h"
#include "video/window.h"

namespace carry::sandbox {

namespace {

constexpr double kStepSeconds = 0.1;  // what one single step advances [s]
constexpr double kNewObstacle = 0.5;  // size of an obstacle added by a click [m]

class Viewer {
 public:
  Viewer(const Scenario& s, const ViewOptions& o)
      : o_(o), scenario_(s), window_("carry view", {o.width, o.height}, kPanelWidth) {
    ui_.speed = o.time_scale;
    ui_.save_path = o.save_path.empty() ? scenario_.name + "_edited.yaml" : o.save_path;
    if (scenario_.planner.enabled && scenario_.task.route.empty()) replan();
    restart();
    fit_camera();
    ui_.paused = o.start_paused;
    user_panned_ = o.has_center || o.scale > 0;  // a camera given on the command line stays put
  }

  int run() {
    using clock = std::chrono::steady_clock;
    auto last = clock::now();
    const auto start = last;
    long frames = 0;
    while (window_.open()) {
      window_.begin_frame();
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
        status("paused at t = " + number(sim_->world().time()) + " s (--pause-at)");
      }
      if (sim_->finished() && !ui_.paused) {
        ui_.paused = true;
        status(sim_->goal_time() >= 0.0 ? "goal reached at t = " + number(sim_->goal_time()) + " s: r runs again"
                                        : "run ended at t = " + number(sim_->world().time()) + " s: r runs again");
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

  // --- the run -------------------------------------------------------------
  void restart() {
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

  void advance(double seconds) {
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
      status(std::string(loop_->info().diverged ? "diverged" : "welds torn") + " at t = " + number(w.time()) +
             " s, as carry run would report it: r resets");
    }
  }

  void fit_camera() {
    const video::Camera fit = course_framing(scenario_, {o_.width, o_.height}, ui_.charts);
    renderer_->set_camera(o_.has_center ? o_.center : fit.center(), o_.scale > 0 ? o_.scale : fit.scale());
  }

  void replan() {
    try {
      scenario_.task.route.clear();
      scenario_ = with_route(scenario_, plan_route(scenario_));
      status("planned " + std::to_string(scenario_.task.route.size() - 1) + " goal lines");
    } catch (const planning::PlanningError& e) {
      status(std::string("planning failed: ") + e.what());
    }
  }

  // Live changes keep the run going.
  void apply_agents() { sim_->set_parameters(scenario_); }
  void apply_obstacles() {
    sim_->world_mut().set_obstacles(scenario_.course.obstacles);
    capture_ = std::make_unique<SceneCapture>(scenario_);
  }

  // --- input ---------------------------------------------------------------
  bool handle_key(const video::KeyPress& key) {
    using Kind = video::KeyPress::Kind;
    const char k = key.kind == Kind::Character ? key.character : 0;
    if (entry_.active()) return type_entry(key), true;
    if (k == 'e') return entry_.start(), true;
    if (k == 'q' || key.kind == Kind::Escape) return false;
    if (k == ' ') ui_.paused = !ui_.paused, status(ui_.paused ? "paused" : "running");
    else if (k == '.' || k == 'n') step_once();
    else if (k == 'r') reset();
    else if (k == '+' || k == '=') ui_.speed = std::min(1000.0, ui_.speed * 2), status("speed x" + number(ui_.speed));
    else if (k == '-') ui_.speed = std::max(0.125, ui_.speed / 2), status("speed x" + number(ui_.speed));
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

  void handle_mouse(const video::MouseEvent& e) {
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
        drag_from_ = drag_start_ = w;
        if (dragging_ >= 0) before_drag_problem_ = file_problem(scenario_);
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
          const std::string why = file_problem(scenario_);
          if (!why.empty() && why != before_drag_problem_) {
            move_obstacle(dragging_, drag_start_ - drag_from_);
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

  // --- edits ---------------------------------------------------------------
  void add_obstacle(const Eigen::Vector2d& at) {
    Scenario edited = scenario_;
    edited.course.obstacles.push_back(new_obstacle(at, ui_.add_box, kNewObstacle));
    if (const std::string why = file_problem(edited); !why.empty() && why != file_problem(scenario_))
      return status("refused: " + why);
    scenario_ = edited;
    apply_obstacles();
    status(std::string("added a ") + (ui_.add_box ? "box" : "circle") + " at (" + number(at.x()) + ", " + number(at.y()) + ")");
  }

  void move_obstacle(int i, const Eigen::Vector2d& by) {
    translate(scenario_.course.obstacles[i], by);
    apply_obstacles();
  }

  void delete_at(const Eigen::Vector2d& at) {
    const int i = sim_->world().obstacle_at(at);
    if (i < 0) return status("no obstacle under the mouse");
    delete_obstacle(i);
  }

  void delete_obstacle(int i) {
    scenario_.course.obstacles.erase(scenario_.course.obstacles.begin() + i);
    apply_obstacles();
    status("obstacle deleted");
  }

  void toggle_avoidance() {
    status(sandbox::toggle_avoidance(scenario_));
    apply_agents();
  }

  void save() { status(save_edited(scenario_, o_.save_path.empty() ? scenario_.name + "_edited.yaml" : o_.save_path)); }

  void start_recording() {
    const std::string prefix = o_.record_prefix.empty() ? scenario_.name + "_view" : o_.record_prefix;
    const std::string path = prefix + "_" + std::to_string(++recordings_) + ".mp4";
    status(ViewRecording::start(recording_, path, cv::Size(o_.width, o_.height), sim_->world().time(), ui_.speed));
  }

  void stop_recording() {
    if (recording_) status(ViewRecording::stop(recording_));
  }

  // --- exact entry: e, then NAME=VALUE and Enter -------------------------------
  void type_entry(const video::KeyPress& key) {
    using Kind = video::KeyPress::Kind;
    switch (entry_.key(key.kind == Kind::Escape, key.kind == Kind::Character, key.character)) {
      case TextEntry::Outcome::Cancelled: return status("entry cancelled");
      case TextEntry::Outcome::Entered: return apply_entry(entry_.text());
      case TextEntry::Outcome::Typing: return;
    }
  }

  void apply_entry(const std::string& text) {
    Scenario edited = scenario_;
    if (const std::string why = set_live_value(edited, text); !why.empty()) return status(why);
    apply_live(edited, text + " (typed)");
  }

  // A live value changed (typed with e, or in a panel): the run goes on with it.
  void apply_live(const Scenario& edited, const std::string& what) {
    try {
      sim_->set_parameters(edited);  // checks the gains before they become the window's
      scenario_ = edited;
      status(what);
    } catch (const std::exception& e) {
      status(std::string("refused: ") + e.what());
    }
  }

  // --- what the panels asked -------------------------------------------------
  void carry_out(const PanelRequests& asked) {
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
  // the same message); a value the law reads only at the start restarts the run.
  void apply_edit(const Scenario& edited, const std::string& what) {
    if (const std::string why = file_problem(edited); !why.empty() && why != file_problem(scenario_))
      return status("refused: " + why);
    if (needs_restart(scenario_, edited)) {
      scenario_ = edited;
      restart();
      return status(what + ": run restarted");
    }
    apply_live(edited, what);
  }

  // "" when a file of the scenario would load, else the loader's message: what Save writes
  // must be a file carry run accepts.
  static std::string file_problem(const Scenario& s) {
    try {
      Scenario file = s;
      file.task.route.clear();
      parse_scenario(scenario_yaml(file), "the window");
      return "";
    } catch (const std::exception& e) {
      return e.what();
    }
  }

  static bool needs_restart(const Scenario& a, const Scenario& b) {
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

  void step_once() { ui_.paused = true, advance(kStepSeconds), status("stepped 0.1 s"); }
  void reset() { restart(), ui_.paused = false, status("reset"); }
  void cycle_rays() {
    using Rays = PanelState::Rays;
    ui_.rays = ui_.rays == Rays::Hits ? Rays::Full : ui_.rays == Rays::Full ? Rays::Off : Rays::Hits;
    status(ui_.rays == Rays::Hits ? "rays: hit points" : ui_.rays == Rays::Full ? "rays: in full" : "rays: off");
  }

  // The robot under a scene point: within its disc, or 8 px of it when drawn small.
  int robot_at(const Eigen::Vector2d& w) const {
    const double reach = std::max(scenario_.robots.radius, 8.0 / renderer_->camera().scale());
    int best = -1;
    double best_d = reach;
    for (int i = 0; i < sim_->world().robot_count(); ++i) {
      const double d = (sim_->world().robot_position(i) - w).norm();
      if (d <= best_d) best = i, best_d = d;
    }
    return best;
  }

  // --- drawing ----------------------------------------------------------------
  void zoom(double f) { renderer_->set_camera(renderer_->camera().center(), renderer_->camera().scale() * f); }
  void pan(const Eigen::Vector2d& pixels) {
    user_panned_ = true;
    const auto& c = renderer_->camera();
    renderer_->set_camera(c.center() + Eigen::Vector2d(pixels.x(), -pixels.y()) / c.scale(), c.scale());
  }
  double goal_grab_radius() const { return std::max(scenario_.task.goal.tolerance, 12.0 / renderer_->camera().scale()); }

  static std::string number(double v) { return number_text(v); }
  void status(const std::string& s) { status_ = s; }

  // Unless the user panned or follows, the camera re-centres on the payload near the
  // view's edge (the run would otherwise leave the window).
  void keep_payload_in_view() {
    if (ui_.follow || user_panned_) return;
    renderer_->set_camera(recentred(renderer_->camera(), sim_->world().com_position()), renderer_->camera().scale());
  }

  void draw_world() {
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

  void draw() {
    const cv::Rect v = renderer_->camera().viewport();
    if (!broken_ || frame_.empty()) draw_world();  // a broken state is not drawn: the last frame stays
    const std::string line = entry_.active() ? "type NAME=VALUE, Enter applies, Esc cancels (" +
                                                   live_value_names(scenario_) + "):  " + entry_.text() + "_"
                                       : std::string(ui_.paused ? "PAUSED" : "running") + "  x" + number(ui_.speed) +
                             "  repulsive " + (scenario_.avoidance.enabled ? "on" : "off") + "  click adds " +
                             (ui_.add_box ? "box" : "circle") + "  |  " + status_ + "   (h: help)";
    draw_status_line(frame_, v, line);
  }

  ViewOptions o_;
  Scenario scenario_;  // the scenario with every edit so far
  video::Window window_;
  std::unique_ptr<Simulation> sim_;
  std::unique_ptr<StepLoop> loop_;  // steps sim_
  std::unique_ptr<SceneCapture> capture_;
  std::unique_ptr<video::Renderer> renderer_;
  std::unique_ptr<ViewRecording> recording_;
  cv::Mat frame_;
  bool broken_ = false;  // diverged or welds torn: stepping stops until a reset
  PanelState ui_;  // what the panels show and switch: pause, speed, camera, rays, the picked robot
  Panels panels_;
  int dragging_ = -1, recordings_ = 0, pressed_robot_ = -1;
  bool user_panned_ = false;    // the user moved the camera: no auto-framing
  bool paused_at_ = false;      // --pause-at has paused the run once
  TextEntry entry_;             // e: the keys type a NAME=VALUE entry
  bool dragging_goal_ = false, moved_ = false;
  cv::Point press_, panning_from_;
  Eigen::Vector2d drag_from_ = Eigen::Vector2d::Zero(), mouse_world_ = Eigen::Vector2d::Zero();
  Eigen::Vector2d drag_start_ = Eigen::Vector2d::Zero();  // where the drag of an obstacle began
  std::string before_drag_problem_;                       // file_problem() then
  std::string status_ = "ready";
  ViewReport report_;  // --report-state
};

}  // namespace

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
