#pragma once
// One whole run: a Scenario stepped to its duration; telemetry, summary, and on
// request an annotated MP4 and the paper-style PNG figures.

#include <atomic>
#include <optional>
#include <string>
#include <vector>

#include "sandbox/scenario.h"
#include "sandbox/summary.h"
#include "planning/planning_problem.h"
#include "video/renderer.h"

namespace carry::sandbox {

struct VideoOptions {
  std::string path;              ///< the .mp4 to write
  double fps = 30.0;             ///< frames per second of video, (0, 240]
  double speed = 10.0;           ///< simulated seconds per second of video, > 0
  video::RenderOptions render;   ///< size, follow camera, charts
};

struct RunOptions {
  std::string out_dir = ".";                ///< created if missing
  const std::atomic<bool>* stop = nullptr;  ///< set (by a signal handler) to stop early
  std::optional<VideoOptions> video;        ///< write an annotated MP4
  bool figures = false;                     ///< write snapshots.png, timeseries.png, estimates.png
  bool progress = true;                     ///< a progress bar when stderr is a terminal
};

struct RunResult {
  RunInfo info;
  std::optional<planning::Plan> plan;        ///< when the scenario has a planner
  std::string summary_json;                  ///< what summary.json holds
  std::string telemetry_path, summary_path;  ///< "" where not written
  std::string video_path;                    ///< "" where not written
  int video_frames = 0;
  std::vector<std::string> figure_paths;
};

/// Frames of a video of `duration` simulated seconds: ceil(duration * fps / speed).
int video_frame_count(double duration, double fps, double speed);

/// Plans first when the scenario has a planner (planning::PlanningError when it
/// cannot). Throws std::runtime_error (video::VideoError for the MP4) when an
/// output cannot be written.
RunResult run_scenario(const Scenario& scenario, const RunOptions& options);

}  // namespace carry::sandbox
