#pragma once
// What a sweep's plots are drawn from, in plain numbers (sweep_plots.h draws them):
// a metric against an axis with its band, one line per value of a second axis, and a
// success-rate heat map over two axes. The sweep's aggregation fills them.

#include <string>
#include <vector>

namespace carry::video {

/// One point of a metric-against-axis plot: the cell's axis value (its label, and
/// its number when the axis is numeric) with the mean and the band around it.
struct BandPoint {
  std::string label;
  double x = 0.0;      ///< used when every point of the plot is numeric
  bool numeric = false;
  double mean = 0.0, lo = 0.0, hi = 0.0;  ///< the band: the 95 % interval (or min..max)
  int count = 0;
};

/// One line with its band; `name` goes into the legend (empty: no legend).
struct BandSeries {
  std::string name;
  std::vector<BandPoint> points;  ///< in axis order; every series of a plot has the same labels
};

struct BandPlot {
  std::string title, x_label, y_label;
  std::vector<BandSeries> series;
};

struct HeatMap {
  std::string title, x_label, y_label;
  std::vector<std::string> xs, ys;               ///< column and row labels
  std::vector<std::vector<double>> rate;         ///< rate[row][column] in [0, 1]; NaN: no runs
  std::vector<std::vector<int>> runs;            ///< runs per cell
};

}  // namespace carry::video
