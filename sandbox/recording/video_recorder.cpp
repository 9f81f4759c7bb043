#include "sandbox/recording/video_recorder.h"

#include <cmath>

namespace carry::sandbox {

int video_frame_count(double duration, double fps, double speed) {
  return static_cast<int>(std::ceil(duration * fps / speed - 1e-9));
}

RunExtent::RunExtent(const Scenario& sc)
    : lo_(sc.payload.position), hi_(sc.payload.position),
      reach_(0.5 * sc.payload.size.norm() + sc.robots.radius),
      every_(std::max(1LL, std::llround(sc.simulation.duration / sc.simulation.dt) / 400)) {}

void RunExtent::take(const Simulation& sim) {
  const Eigen::Vector2d c = sim.world().payload_position(), r = Eigen::Vector2d::Constant(reach_);
  lo_ = lo_.cwiseMin(c - r);
  hi_ = hi_.cwiseMax(c + r);
}

VideoRecorder::VideoRecorder(const Scenario& sc, const VideoOptions& o, const std::atomic<bool>* stop)
    : robots_(static_cast<int>(sc.robots.attach.size())), options_(o), capture_(sc), extent_(sc), stop_(stop) {
  options_.render.typical_force = typical_robot_force(sc);
  writer_ = std::make_unique<video::Mp4Writer>(o.path, o.render.size, o.fps);
  total_ = video_frame_count(sc.simulation.duration, o.fps, o.speed);
  frame_dt_ = o.speed / o.fps;
  half_step_ = 0.5 * sc.simulation.dt;
  if (o.render.follow)
    renderer_ = std::make_unique<video::Renderer>(options_.render, sc.payload.position, sc.payload.position,
                                                  sc.simulation.duration, robots_);
}

void VideoRecorder::start(const Simulation& sim) {
  extent_.start(sim);
  take(sim);
}

void VideoRecorder::step(const Simulation& sim) {
  extent_.step(sim);
  take(sim);
}

void VideoRecorder::take(const Simulation& sim) {
  while (taken_ < total_ && sim.world().time() >= taken_ * frame_dt_ - half_step_) {
    ++taken_;
    if (renderer_)
      draw(capture_(sim));
    else
      kept_.push_back(capture_(sim));
  }
}

void VideoRecorder::draw(const video::SceneView& scene) {
  renderer_->draw(scene, frame_);
  writer_->write(frame_);
  ++written_;
  if (on_frame_) on_frame_(written_);
}

void VideoRecorder::end(const Simulation& sim, const RunInfo&) {
  if (!renderer_) {
    renderer_ = std::make_unique<video::Renderer>(options_.render, extent_.lo(), extent_.hi(), sim.world().time(),
                                                  robots_);
    for (const auto& scene : kept_) {
      if (stop_ && stop_->load(std::memory_order_relaxed)) break;
      draw(scene);
    }
    kept_.clear();
  }
  writer_->close();
}

}  // namespace carry::sandbox
