#pragma once
// The annotated MP4 of a run, as a step observer: frame k shows the step nearest
// to simulated time k * speed / fps. With a following camera frames are drawn as
// the run goes; a camera that frames the whole run needs the run's extent, so the
// frames' scenes are kept (a few kilobytes each) and drawn at the end, once the
// extent is known: the run is simulated once.

#include <Eigen/Core>
#include <atomic>
#include <functional>
#include <memory>
#include <string>

#include "sandbox/simulation/step_observer.h"

namespace carry::sandbox {

struct VideoOptions {
  std::string path;         ///< the .mp4 to write
  double fps = 30.0;        ///< frames per second of video, (0, 240]
  double speed = 10.0;      ///< simulated seconds per second of video, > 0
  int width = 1280;         ///< frame width [px], >= 320
  int height = 720;         ///< frame height [px], >= 240
  bool follow = false;      ///< camera centred on the payload instead of framing the run
  bool charts = true;       ///< strip charts on the right
};

/// Frames of a video of `duration` simulated seconds: ceil(duration * fps / speed).
int video_frame_count(double duration, double fps, double speed);

/// The box of floor a run covers (the payload and its robots), sampled about 400
/// times over the run, which is plenty: the payload moves slowly.
class RunExtent : public StepObserver {
 public:
  explicit RunExtent(const Scenario& scenario);
  void start(const Simulation& sim) override { take(sim); }
  void step(const Simulation& sim) override {
    if (sim.steps() % every_ == 0 || sim.finished()) take(sim);
  }
  const Eigen::Vector2d& lo() const { return lo_; }
  const Eigen::Vector2d& hi() const { return hi_; }

 private:
  void take(const Simulation& sim);

  Eigen::Vector2d lo_, hi_;  // [m]
  double reach_ = 0.0;       // from the payload's centre [m]
  long long every_ = 1;
};

class VideoRecorder : public StepObserver {
 public:
  /// Opens the MP4 at once (video::VideoError when it cannot), so that a run whose
  /// video cannot be written stops before it has written anything else. A signal
  /// (*stop set) during the run: the frames up to it are still drawn, as the CSV keeps
  /// its rows; during the drawing at the end: drawing stops there. Either way the file
  /// holds at least one frame and plays.
  VideoRecorder(const Scenario& scenario, const VideoOptions& options, const std::atomic<bool>* stop = nullptr);
  ~VideoRecorder() override;

  void start(const Simulation& sim) override;
  void step(const Simulation& sim) override;
  /// Draws what is left to draw and finalizes the file (also after an interruption).
  void end(const Simulation& sim, const RunInfo& info) override;

  /// Called with the number of frames written, as they are written.
  void on_frame(std::function<void(int)> callback);
  int frames() const;
  int total() const;
  /// Why the video is not whole (its file named); empty when it is.
  const std::string& error() const;

 private:
  struct Impl;  // the renderer and the writer: OpenCV stays out of this header
  std::unique_ptr<Impl> impl_;
};

}  // namespace carry::sandbox
