#pragma once
// What an annotated MP4 of a run is asked to be (the drawing itself is the video
// component's, drawing/video_recorder.h), how many frames it has, and the box of floor
// a run covers, which frames the camera.

#include <Eigen/Core>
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
  bool full_rays = false;   ///< each robot's rays in full; false: their hit points only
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

}  // namespace carry::sandbox
