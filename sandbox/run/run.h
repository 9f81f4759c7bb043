#pragma once
// One whole run: plan when the scenario asks for it, build the simulation, attach
// the observers (telemetry, summary, and on request an annotated MP4 and the
// paper-style PNG figures), step it through the one loop, finish the outputs.

#include <atomic>
#include <optional>
#include <stdexcept>
#include <string>
#include <vector>

#include "planning/planning_problem.h"
#include "sandbox/model/scenario.h"
#include "sandbox/recording/summary.h"
#include "sandbox/recording/video_options.h"
#include "sandbox/simulation/step_observer.h"

namespace carry::sandbox {

class Drawing;  // drawing.h

/// An output (telemetry, video, summary) could not be written whole; what() names each
/// file and why. The run itself finished, and the summary (if it could be written) lists
/// them under "outputs_lost".
class OutputError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

struct RunOptions {
  std::string out_dir = ".";                ///< created if missing
  const std::atomic<bool>* stop = nullptr;  ///< set (by a signal handler) to stop early
  std::optional<VideoOptions> video;        ///< write an annotated MP4 (needs `drawing`)
  bool figures = false;                     ///< write snapshots, timeseries, estimates (needs `drawing`)
  const Drawing* drawing = nullptr;         ///< what draws them: video_drawing() of carry::video
  bool progress = true;                     ///< a progress bar when stderr is a terminal
  std::vector<StepObserver*> observers;     ///< more observers of the run (not owned)
};

struct RunResult {
  RunInfo info;
  std::optional<planning::Plan> plan;        ///< when the scenario has a planner
  Summary summary;                           ///< the run's metrics
  std::string summary_json;                  ///< what summary.json holds
  std::string telemetry_path, summary_path;  ///< "" where not written
  std::string video_path;                    ///< "" where not written
  int video_frames = 0;
  std::vector<std::string> figure_paths;
};

/// Plans first when the scenario has a planner (planning::PlanningError when it
/// cannot). Throws InputError when a video or figures are asked for without a drawing,
/// std::runtime_error (video::VideoError for the MP4) when an output cannot be written.
RunResult run_scenario(const Scenario& scenario, const RunOptions& options);

}  // namespace carry::sandbox
