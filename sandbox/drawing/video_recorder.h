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

#include "sandbox/recording/video_options.h"
#include "sandbox/run/drawing.h"

namespace carry::sandbox {

class VideoRecorder : public VideoOutput {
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
  void on_frame(std::function<void(int)> callback) override;
  int frames() const override;
  int total() const override;
  /// Why the video is not whole (its file named); empty when it is.
  const std::string& error() const override;

 private:
  struct Impl;  // the renderer and the writer: OpenCV stays out of this header
  std::unique_ptr<Impl> impl_;
};

}  // namespace carry::sandbox
