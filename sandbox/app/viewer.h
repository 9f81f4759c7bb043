#pragma once
// `carry view`: the interactive sandbox. The simulation runs live in a window
// drawn by the video renderer; the user pauses, steps, drags and adds obstacles,
// moves the goal (the plan is redone), switches the laws and edits their parameters in
// the panels, records an MP4 and saves the edited course. This file is the control
// logic's entry point (the session: viewer_session.h); view_panels.h the panels,
// video/window.h the GLFW window.

#include <Eigen/Core>
#include <string>

#include "sandbox/model/scenario.h"

namespace carry::sandbox {

struct ViewOptions {
  int width = 1280, height = 720;  ///< frame size [px]
  double time_scale = 10.0;        ///< simulated seconds per wall-clock second, > 0
  std::string save_path;           ///< where 's' saves the edited scenario
  std::string record_prefix;       ///< 'm' records to PREFIX_1.mp4, PREFIX_2.mp4, ...
  bool has_center = false;         ///< start the camera here instead of on the course
  Eigen::Vector2d center{0.0, 0.0};
  double scale = 0.0;              ///< pixels per metre at the start; 0: fit the course
  double quit_after = 0.0;         ///< close by itself after this many wall seconds (benchmarks); 0: never
  bool report_fps = false;         ///< print drawn frames per second on exit
  bool start_paused = false;       ///< open paused at t = 0
  double pause_at = 0.0;           ///< pause when the simulated time reaches this [s]; 0: never
  bool report_state = false;       ///< print each frame's changed status and HUD lines, and the state on exit
};

/// Runs the window until the user quits; returns the exit code (1 without a display).
int run_viewer(const Scenario& scenario, const ViewOptions& options);

}  // namespace carry::sandbox
