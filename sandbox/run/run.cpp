#include "sandbox/run/run.h"

#include <filesystem>
#include <memory>
#include <stdexcept>

#include "sandbox/model/atomic_file.h"
#include "sandbox/model/input_error.h"
#include "sandbox/recording/figure_recorder.h"
#include "sandbox/recording/progress.h"
#include "sandbox/recording/summary.h"
#include "sandbox/recording/telemetry.h"
#include "sandbox/run/drawing.h"
#include "sandbox/run/route.h"
#include "sandbox/run/step_loop.h"

namespace carry::sandbox {

namespace {

// The progress bar on a terminal: simulated time, then the frames as they are written.
class ProgressObserver : public StepObserver {
 public:
  ProgressObserver(double duration, VideoOutput* video)
      : progress_(duration, video ? video->total() : 0), video_(video) {
    if (video_) video_->on_frame([this](int frames) { progress_.update(time_, frames); });
  }
  void step(const Simulation& sim) override {
    time_ = sim.time();
    if (sim.steps() % 256 == 0) progress_.update(time_, video_ ? video_->frames() : 0);
  }
  void end(const Simulation&, const RunInfo&) override { progress_.finish(); }

 private:
  Progress progress_;
  VideoOutput* video_;
  double time_ = 0.0;
};

}  // namespace

RunResult run_scenario(const Scenario& unplanned, const RunOptions& options) {
  namespace fs = std::filesystem;
  RunResult result;
  if (!options.drawing && options.video) throw InputError(no_drawing_message("--video " + options.video->path));
  if (!options.drawing && options.figures) throw InputError(no_drawing_message("--figures"));
  Scenario scenario = unplanned;
  if (scenario.planner.enabled && scenario.task.route.empty()) {
    result.plan = plan_route(scenario, options.stop);
    scenario = with_route(scenario, *result.plan);
  }
  std::error_code ec;
  fs::create_directories(options.out_dir, ec);
  if (ec) throw std::runtime_error(options.out_dir + ": cannot create the output folder: " + ec.message());

  if (options.video) {  // one file must not be written as two outputs
    const auto video = fs::weakly_canonical(options.video->path);
    for (const std::string& name : {scenario.outputs.telemetry, scenario.outputs.summary})
      if (!name.empty() && fs::weakly_canonical(fs::path(options.out_dir) / name) == video)
        throw InputError("--video " + options.video->path + ": is also the run's " + name + "; give another file");
  }
  Simulation sim(scenario);
  StepLoop loop(sim);
  // The video first: if its writer cannot open, nothing else has been written.
  std::unique_ptr<VideoOutput> video;
  if (options.video) {
    video = options.drawing->video(scenario, *options.video, options.stop);
    result.video_path = options.video->path;
  }
  std::unique_ptr<TelemetryCsv> csv;
  if (!scenario.outputs.telemetry.empty()) {
    result.telemetry_path = (fs::path(options.out_dir) / scenario.outputs.telemetry).string();
    csv = std::make_unique<TelemetryCsv>(result.telemetry_path, sim.robot_count(),
                                         TelemetryCsv::rows_every(scenario.outputs.telemetry_interval,
                                                                  scenario.simulation.dt));
  }
  SummaryRecorder summary;
  std::unique_ptr<FigureRecorder> figures;
  if (options.figures) figures = std::make_unique<FigureRecorder>(scenario);
  std::unique_ptr<ProgressObserver> progress;
  if (options.progress) progress = std::make_unique<ProgressObserver>(scenario.simulation.duration, video.get());

  loop.add(summary);
  if (csv) loop.add(*csv);
  if (figures) loop.add(*figures);
  for (StepObserver* o : options.observers) loop.add(*o);
  if (video) loop.add(*video);
  if (progress) loop.add(*progress);  // ends after the video, whose last frames it counts
  result.info = loop.run(options.stop);
  // A signal while the video's last frames were drawn: the run is complete, its video is not.
  if (options.stop && options.stop->load(std::memory_order_relaxed)) result.info.interrupted = true;
  if (video) result.video_frames = video->frames();

  // Outputs that failed while the run went on (a full disk): the summary says what was lost.
  std::vector<std::string> lost;
  if (csv && !csv->error().empty()) lost.push_back(csv->error());
  if (video && !video->error().empty()) lost.push_back(video->error());

  result.summary = summary.summary(sim, result.info);
  Json summary_json = to_json(result.summary);
  if (result.plan) summary_json["plan"] = plan_json(*result.plan);
  if (!lost.empty()) summary_json["outputs_lost"] = lost;
  result.summary_json = summary_json.dump(2) + "\n";
  if (!scenario.outputs.summary.empty()) {
    result.summary_path = (fs::path(options.out_dir) / scenario.outputs.summary).string();
    try {
      write_file_atomically(result.summary_path, result.summary_json);
    } catch (const std::runtime_error& e) {
      lost.push_back(e.what());
    }
  }
  if (lost.empty() && figures && !result.info.diverged && !result.info.welds_failed)
    result.figure_paths = options.drawing->figures(figures->data(), options.out_dir);
  if (!lost.empty()) {
    std::string what;
    for (const auto& l : lost) what += (what.empty() ? "" : "; ") + l;
    throw OutputError(what);
  }
  return result;
}

}  // namespace carry::sandbox
