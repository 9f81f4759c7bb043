#pragma once
// The plots of an aggregated sweep, from its cells' statistics (aggregate.cpp computes them):
// which plots a sweep gets (experiments.md, "Plots"), their data and labels with units,
// drawn through the video component's Drawing. Private to the experiments layer.

#include <map>
#include <string>
#include <vector>

namespace carry::sandbox {

class Drawing;

/// One cell's value of a metric or its success rate: the mean (the rate) with its 95 %
/// interval (Student's t; Wilson) and the number of values (runs) behind it.
struct CellStats {
  double mean = 0.0, lo = 0.0, hi = 0.0;
  int n = 0;
};

struct AggregatedCells {
  std::string title;                            ///< the sweep file's name without extension
  std::vector<std::string> axes;                ///< the cells' axes, every one but the seed
  std::vector<std::vector<std::string>> cells;  ///< per cell, its value on each axis
  std::vector<std::string> metrics;
  std::map<std::string, std::vector<CellStats>> band;  ///< per metric, per cell
  std::vector<CellStats> rate;                         ///< per cell: the success rate
};

/// Draws the plots into plots_dir (created); returns the files written.
std::vector<std::string> draw_sweep_plots(const AggregatedCells& data, const std::string& plots_dir,
                                          const Drawing& drawing);

}  // namespace carry::sandbox
