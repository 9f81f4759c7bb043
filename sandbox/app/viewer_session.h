#pragma once
// The state of one `carry view` session and what it does, in three files by concern:
// viewer.cpp the frame loop, the run and the drawing; viewer_input.cpp the keys, the mouse
// and the `e` entry; viewer_edits.cpp the edits of the course and the scenario, and what
// the panels asked. Private to sandbox/app (run_viewer() in viewer.h is the entry point).

#include <Eigen/Core>
#include <memory>
#include <string>

#include "sandbox/app/view_panels.h"
#include "sandbox/app/view_recording.h"
#include "sandbox/app/view_report.h"
#include "sandbox/app/viewer.h"
#include "sandbox/recording/scene_capture.h"
#include "sandbox/run/step_loop.h"
#include "sandbox/simulation/simulation.h"
#include "video/renderer.h"
#include "video/window.h"

namespace carry::sandbox {

class Viewer {
 public:
  Viewer(const Scenario& s, const ViewOptions& o);
  int run();

 private:
  static constexpr double kStepSeconds = 0.1;  // what one single step advances [s]
  static constexpr double kNewObstacle = 0.5;  // size of an obstacle added by a click [m]

  // The run (viewer.cpp).
  void restart();
  void advance(double seconds);
  void fit_camera();
  void follow_window_size();  // the scene drawn at the size the window has room for
  void replan();
  void apply_obstacles();  // the course's edits into the running world
  void keep_payload_in_view();
  void draw_world();
  void draw();

  // Input (viewer_input.cpp).
  bool handle_key(const video::KeyPress& key);  ///< false: quit
  void handle_mouse(const video::MouseEvent& e);
  void type_entry(const video::KeyPress& key);
  void apply_entry(const std::string& text);
  int robot_at(const Eigen::Vector2d& w) const;
  void zoom(double f);
  void pan(const Eigen::Vector2d& pixels);
  double goal_grab_radius() const;
  void cycle_rays();

  // Edits (viewer_edits.cpp).
  void add_obstacle(const Eigen::Vector2d& at);
  void move_obstacle(int i, const Eigen::Vector2d& by);
  void delete_at(const Eigen::Vector2d& at);
  void delete_obstacle(int i);
  void toggle_avoidance();
  void save();
  void start_recording();
  void stop_recording();
  void apply_live(const Scenario& edited, const std::string& what);
  void apply_edit(const Scenario& edited, const std::string& what);
  void carry_out(const PanelRequests& asked);
  void step_once();
  void reset();

  void status(const std::string& s) { status_ = s; }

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
  Scenario before_drag_;  // the scenario when an obstacle's drag began: a refused drop goes back to it
  std::string status_ = "ready";
  ViewReport report_;  // --report-state
};

}  // namespace carry::sandbox
