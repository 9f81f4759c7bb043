#pragma once
// A small line-plot drawer: axes box, nice ticks with units, a title with an
// inline legend. One implementation serves the video's strip charts and the
// PNG figures.

#include <opencv2/core.hpp>

#include <string>
#include <vector>

namespace carry::video {

struct Series {
  std::string label;  ///< shown in the legend; "" for none
  cv::Scalar color;
  std::vector<double> x, y;
  int thickness = 1;
};

struct PlotSpec {
  std::string title;    ///< e.g. "sigma_x, sigma_y [m]" (Hershey fonts are ASCII)
  std::string x_label;  ///< "" to leave out
  double x_min = 0.0, x_max = 1.0;
  double font_scale = 0.4;
  bool symmetric_y = false;  ///< y range symmetric about 0
  double min_span = 0.0;     ///< the y range spans at least this, about the data's middle
};

void draw_plot(cv::Mat& image, const cv::Rect& area, const PlotSpec& spec,
               const std::vector<Series>& series);

/// A "nice" tick step (1, 2 or 5 times a power of ten) giving about `count` ticks over `range`.
double nice_step(double range, int count);
/// Compact text for a tick value at the given step.
std::string tick_label(double value, double step);

}  // namespace carry::video
