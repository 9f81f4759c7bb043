#include "sandbox/drawing/video_recorder.h"

#include <cmath>
#include <vector>

#include "sandbox/recording/scene_capture.h"
#include "sandbox/simulation/world.h"
#include "video/mp4_writer.h"
#include "video/renderer.h"

namespace carry::sandbox {

struct VideoRecorder::Impl {
  Impl(const Scenario& sc, const VideoOptions& o, const std::atomic<bool>* stop)
      : robots(static_cast<int>(sc.robots.attach.size())), capture(sc), extent(sc), stop(stop) {
    render.size = {o.width, o.height};
    render.follow = o.follow;
    render.charts = o.charts;
    render.full_rays = o.full_rays;
    render.typical_force = typical_robot_force(sc);
    writer = std::make_unique<video::Mp4Writer>(o.path, render.size, o.fps);
    total = video_frame_count(sc.simulation.duration, o.fps, o.speed);
    frame_dt = o.speed / o.fps;
    half_step = 0.5 * sc.simulation.dt;
    if (o.follow)
      renderer = std::make_unique<video::Renderer>(render, sc.payload.position, sc.payload.position,
                                                   sc.simulation.duration, robots);
  }

  void take(const Simulation& sim) {
    while (taken < total && sim.world().time() >= taken * frame_dt - half_step) {
      ++taken;
      if (renderer)
        draw(capture(sim));
      else
        kept.push_back(capture(sim));
    }
  }

  void draw(const video::SceneView& scene) {
    renderer->draw(scene, frame);
    writer->write(frame);
    ++written;
    if (on_frame) on_frame(written);
  }

  int robots;
  SceneCapture capture;
  RunExtent extent;
  const std::atomic<bool>* stop;
  video::RenderOptions render;
  std::unique_ptr<video::Renderer> renderer;  // made at the start when following, else at the end
  std::unique_ptr<video::Mp4Writer> writer;
  std::vector<video::SceneView> kept;         // framed camera: the frames' scenes until the end
  std::function<void(int)> on_frame;
  cv::Mat frame;
  std::string error;
  int total = 0, taken = 0, written = 0;
  double frame_dt = 1.0, half_step = 0.0;
};

VideoRecorder::VideoRecorder(const Scenario& sc, const VideoOptions& o, const std::atomic<bool>* stop)
    : impl_(std::make_unique<Impl>(sc, o, stop)) {}

VideoRecorder::~VideoRecorder() = default;

void VideoRecorder::on_frame(std::function<void(int)> callback) { impl_->on_frame = std::move(callback); }
int VideoRecorder::frames() const { return impl_->written; }
int VideoRecorder::total() const { return impl_->total; }

void VideoRecorder::start(const Simulation& sim) {
  impl_->extent.start(sim);
  impl_->take(sim);
}

void VideoRecorder::step(const Simulation& sim) {
  impl_->extent.step(sim);
  impl_->take(sim);
}

void VideoRecorder::end(const Simulation& sim, const RunInfo& info) {
  Impl& m = *impl_;
  // A run that ended between frames (at the goal): its last state is the last frame.
  if (!info.interrupted && m.taken > 0 && m.taken < m.total &&
      sim.world().time() > (m.taken - 1) * m.frame_dt + m.half_step) {
    ++m.taken;
    if (m.renderer)
      m.draw(m.capture(sim));
    else
      m.kept.push_back(m.capture(sim));
  }
  if (!m.renderer) {
    m.renderer = std::make_unique<video::Renderer>(m.render, m.extent.lo(), m.extent.hi(), sim.world().time(),
                                                   m.robots);
    // Stopped while simulating: the video holds the run up to the signal, as the CSV
    // does. Stopped while drawing: drawing ends there, the file stays playable.
    const bool stopped_before = m.stop && m.stop->load(std::memory_order_relaxed);
    for (const auto& scene : m.kept) {
      if (!stopped_before && m.stop && m.stop->load(std::memory_order_relaxed) && m.written > 0) break;
      m.draw(scene);
    }
    m.kept.clear();
  }
  if (m.written == 0) m.draw(m.capture(sim));  // an MP4 without a frame plays nowhere
  try {
    m.writer->close();
  } catch (const video::VideoError& e) {
    m.error = e.what();
  }
}

const std::string& VideoRecorder::error() const { return impl_->error; }

}  // namespace carry::sandbox
