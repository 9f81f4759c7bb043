#pragma once
// What carry draws, behind an interface: the annotated MP4 of a run, the paper's
// figures, a plan's map and a sweep's plots. The core fills the plain data
// (video/figure_data.h, video/plot_data.h) and needs neither OpenCV nor cairo; the
// video component draws them (drawing/video_drawing.h gives its Drawing). A run or sweep
// asked for a drawn output without a Drawing fails with a message that says so.

#include <atomic>
#include <functional>
#include <memory>
#include <string>
#include <vector>

#include "sandbox/recording/video_options.h"
#include "video/figure_data.h"
#include "video/plot_data.h"

namespace carry::sandbox {

/// A run's MP4 as it is written, a step observer.
class VideoOutput : public StepObserver {
 public:
  /// Called with the number of frames written, as they are written.
  virtual void on_frame(std::function<void(int)> callback) = 0;
  virtual int frames() const = 0;
  virtual int total() const = 0;
  /// Why the video is not whole (its file named); empty when it is.
  virtual const std::string& error() const = 0;
};

class Drawing {
 public:
  virtual ~Drawing() = default;
  /// Opens the MP4 at once (and throws when it cannot), so that nothing else is written first.
  virtual std::unique_ptr<VideoOutput> video(const Scenario& scenario, const VideoOptions& options,
                                             const std::atomic<bool>* stop) const = 0;
  /// The figures into `dir` (which exists) as PNG, SVG and PDF; their paths.
  virtual std::vector<std::string> figures(const video::FigureData& data, const std::string& dir) const = 0;
  /// The plan's map as a PNG at `path`.
  virtual void plan_map(const video::PlanFigureData& data, const std::string& path) const = 0;
  /// PATH_STEM.png and PATH_STEM.svg; their paths.
  virtual std::vector<std::string> band_plot(const video::BandPlot& plot, const std::string& path_stem) const = 0;
  virtual std::vector<std::string> heat_map(const video::HeatMap& map, const std::string& path_stem) const = 0;
};

/// The message of a run or command that asks for a drawn output (`what`: "--video",
/// "figures") when no Drawing was given: carry's core alone draws nothing.
std::string no_drawing_message(const std::string& what);

}  // namespace carry::sandbox
