#pragma once
// The window's Dear ImGui panels, in a column right of the scene: run, scenario (the control
// and avoidance laws, each parameter of their tables with its unit and exact value), sensors,
// floor, obstacles, camera, the robot picked in the scene, and help. Immediate mode: drawn
// every frame from the viewer's state; what the user did comes back as PanelRequests, which
// the viewer carries out (an edited scenario is checked as a file would be before it runs).

#include <opencv2/core.hpp>

#include <chrono>
#include <map>
#include <optional>
#include <string>
#include <vector>

#include "sandbox/simulation/simulation.h"

namespace carry::sandbox {

constexpr int kPanelWidth = 400;  ///< [px] the column of panels right of the scene

/// What the panels show and switch directly.
struct PanelState {
  bool paused = false;
  double speed = 10.0;  ///< simulated seconds per wall second
  bool recording = false;
  std::string save_path;
  bool follow = false, charts = true;
  enum class Rays { Off, Hits, Full };
  Rays rays = Rays::Hits;  ///< every robot's rays: none, hit points, in full
  int selected_robot = -1;   ///< clicked in the scene: its readings shown, its rays in full
  int hovered_robot = -1;    ///< under the mouse: a tooltip
  bool help = false;         ///< the help panel open (h)
  bool help_changed = false; ///< h pressed since the last frame
  bool add_box = false;      ///< clicks on the floor add boxes, else circles
  double scale = 50.0;       ///< the camera's [px/m], shown
};

/// What the user asked for in this frame's panels.
struct PanelRequests {
  bool step = false, reset = false, record = false, save = false, fit = false, quit = false;
  double zoom = 1.0;                ///< factor on the camera's scale
  int delete_obstacle = -1;         ///< its index
  bool add_obstacle = false;        ///< a PanelState::add_box kind at the view's centre
  std::optional<Scenario> edited;   ///< the scenario with a value changed,
  std::string what;                 ///< and which, for the status line
};

/// The widgets' rectangles on screen (window pixels) by a stable name ("run.pause",
/// "controller.k"): --report-state prints them, the Xvfb tests click there.
using WidgetRects = std::map<std::string, cv::Rect>;

class Panels {
 public:
  /// Draws the column at x = `left` and height `height`. `scenario` is the window's (every
  /// edit so far), `sim` the run's (the readings shown).
  PanelRequests draw(PanelState& state, const Scenario& scenario, const Simulation& sim, int left, int height);
  /// The robot under the mouse as a tooltip (call while drawing the frame).
  void robot_tooltip(const Simulation& sim, int robot) const;
  const WidgetRects& rects() const { return rects_; }

 private:
  struct Frame;
  void run_panel(Frame& f);
  void scenario_panel(Frame& f);
  void sensors_panel(Frame& f);
  void floor_panel(Frame& f);
  void obstacles_panel(Frame& f);
  void camera_panel(Frame& f);
  void robot_panel(Frame& f);
  void help_panel(Frame& f);
  /// One parameter of a table; true when its new value is to be committed. `restarts`: marked
  /// as a value the run takes only at its start.
  bool edit_param(const std::string& id, const agents::ParamSpec& spec, agents::Params& params, bool restarts = false);
  void note(const std::string& name);
  bool header(const char* title, const std::string& name);  // a panel's collapsing header

  /// Refreshes the live readouts (the clock, the picked robot's lines) at most 10 times a
  /// wall second while running: digits that change every frame cannot be read, and the
  /// window redraws the column only when its pixels change.
  void refresh_readouts(const Frame& f);

  WidgetRects rects_;
  int shown_robot_ = -1;  // the robot the Robot panel showed last frame
  struct Readouts {
    std::chrono::steady_clock::time_point at;
    int robot = -1;
    std::string clock;
    std::vector<std::string> robot_lines;
  };
  Readouts readouts_;
  std::map<std::string, std::vector<double>> typing_;  // a value being typed or dragged, by widget
};

}  // namespace carry::sandbox
