#include "sandbox/drawing/video_drawing.h"

#include "sandbox/drawing/video_recorder.h"
#include "video/figures.h"
#include "video/sweep_plots.h"

namespace carry::sandbox {

namespace {

class VideoDrawing final : public Drawing {
 public:
  std::unique_ptr<VideoOutput> video(const Scenario& scenario, const VideoOptions& options,
                                     const std::atomic<bool>* stop) const override {
    return std::make_unique<VideoRecorder>(scenario, options, stop);
  }
  std::vector<std::string> figures(const video::FigureData& data, const std::string& dir) const override {
    return video::write_figures(data, dir);
  }
  void plan_map(const video::PlanFigureData& data, const std::string& path) const override {
    video::write_plan_png(data, path);
  }
  std::vector<std::string> band_plot(const video::BandPlot& plot, const std::string& path_stem) const override {
    return video::write_band_plot(plot, path_stem);
  }
  std::vector<std::string> heat_map(const video::HeatMap& map, const std::string& path_stem) const override {
    return video::write_heat_map(map, path_stem);
  }
};

}  // namespace

const Drawing& video_drawing() {
  static const VideoDrawing drawing;
  return drawing;
}

}  // namespace carry::sandbox
