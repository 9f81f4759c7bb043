#include "sandbox/run.h"

#include <chrono>
#include <cmath>
#include <filesystem>
#include <memory>
#include <stdexcept>

#include "sandbox/progress.h"
#include "sandbox/route.h"
#include "sandbox/scene_capture.h"
#include "sandbox/simulation.h"
#include "sandbox/telemetry.h"
#include "video/figures.h"
#include "video/mp4_writer.h"

namespace carry::sandbox {

int video_frame_count(double duration, double fps, double speed) {
  return static_cast<int>(std::ceil(duration * fps / speed - 1e-9));
}

namespace {

// Renders frame k at simulated time k * speed / fps, at the step nearest to it.
class VideoRecorder {
 public:
  VideoRecorder(const Scenario& sc, const VideoOptions& o) : options_(o), capture_(sc) {
    Eigen::Vector2d lo, hi;
    double end = sc.simulation.duration;
    if (o.render.follow) {
      lo = hi = sc.payload.position;
    } else {
      end = run_bounds(sc, lo, hi);
    }
    video::RenderOptions r = o.render;
    r.typical_force = typical_robot_force(sc);
    renderer_ = std::make_unique<video::Renderer>(r, lo, hi, end,
                                                  static_cast<int>(sc.robots.attach.size()));
    writer_ = std::make_unique<video::Mp4Writer>(o.path, r.size, o.fps);
    total_ = video_frame_count(sc.simulation.duration, o.fps, o.speed);
    frame_dt_ = o.speed / o.fps;
    half_step_ = 0.5 * sc.simulation.dt;
  }

  void observe(const Simulation& sim) {
    while (done_ < total_ && sim.world().time() >= done_ * frame_dt_ - half_step_) {
      renderer_->draw(capture_(sim), frame_);
      writer_->write(frame_);
      ++done_;
    }
  }
  void close() { writer_->close(); }
  int frames() const { return done_; }
  int total() const { return total_; }

 private:
  VideoOptions options_;
  SceneCapture capture_;
  std::unique_ptr<video::Renderer> renderer_;
  std::unique_ptr<video::Mp4Writer> writer_;
  cv::Mat frame_;
  int total_ = 0, done_ = 0;
  double frame_dt_ = 1.0, half_step_ = 0.0;
};

}  // namespace

RunResult run_scenario(const Scenario& unplanned, const RunOptions& options) {
  namespace fs = std::filesystem;
  RunResult result;
  Scenario scenario = unplanned;
  if (scenario.planner.enabled && scenario.task.route.empty()) {
    result.plan = plan_route(scenario);
    scenario = with_route(scenario, *result.plan);
  }
  std::error_code ec;
  fs::create_directories(options.out_dir, ec);
  if (ec) throw std::runtime_error(options.out_dir + ": cannot create the output folder: " + ec.message());

  Simulation sim(scenario);
  SummaryRecorder summary;
  // The video first: if its writer cannot open, nothing else has been written.
  std::unique_ptr<VideoRecorder> video;
  if (options.video) {
    video = std::make_unique<VideoRecorder>(scenario, *options.video);
    result.video_path = options.video->path;
  }
  std::unique_ptr<TelemetryCsv> csv;
  if (!scenario.outputs.telemetry.empty()) {
    result.telemetry_path = (fs::path(options.out_dir) / scenario.outputs.telemetry).string();
    csv = std::make_unique<TelemetryCsv>(result.telemetry_path, sim.world().robot_count());
  }
  std::unique_ptr<FigureRecorder> figures;
  if (options.figures) figures = std::make_unique<FigureRecorder>(scenario);

  const double dt = scenario.simulation.dt;
  const long long rows_every =
      scenario.outputs.telemetry_interval > 0
          ? std::max(1LL, std::llround(scenario.outputs.telemetry_interval / dt))
          : 1;
  std::unique_ptr<Progress> progress;
  if (options.progress)
    progress = std::make_unique<Progress>(scenario.simulation.duration, video ? video->total() : 0);

  const auto start = std::chrono::steady_clock::now();
  long long since_row = 0;
  if (csv) csv->write(sim);
  if (video) video->observe(sim);
  if (figures) figures->observe(sim);
  while (!sim.finished()) {
    if (options.stop && options.stop->load(std::memory_order_relaxed)) {
      result.info.interrupted = true;
      break;
    }
    sim.step();
    summary.observe(sim);
    const Breakdown broken = breakdown(sim.world(), summary.max_attachment_error());  // observe computed it
    if (broken != Breakdown::None) {
      result.info.diverged = broken == Breakdown::Diverged;
      result.info.welds_failed = broken == Breakdown::WeldsFailed;
      break;
    }
    if (csv && ++since_row == rows_every) {
      since_row = 0;
      csv->write(sim);
    }
    if (video) video->observe(sim);
    if (figures) figures->observe(sim);
    if (progress && sim.steps() % 256 == 0) progress->update(sim.world().time(), video ? video->frames() : 0);
  }
  if (progress) progress->finish();
  csv.reset();  // closes the file: every row is complete
  if (video) {
    video->close();  // finalizes the MP4, also after an interruption
    result.video_frames = video->frames();
  }
  result.info.stopped_at = sim.world().time();
  result.info.wall_seconds =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();

  JsonObject summary_json = summary.to_json(sim, result.info);
  if (result.plan) summary_json.add("plan", plan_json(*result.plan));
  result.summary_json = summary_json.dump() + "\n";
  if (!scenario.outputs.summary.empty()) {
    result.summary_path = (fs::path(options.out_dir) / scenario.outputs.summary).string();
    write_file_atomically(result.summary_path, result.summary_json);
  }
  if (figures && !result.info.diverged && !result.info.welds_failed)
    result.figure_paths = video::write_figures(figures->data(), options.out_dir);
  return result;
}

}  // namespace carry::sandbox
