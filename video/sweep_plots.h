#pragma once
// The plots of a sweep, drawn with cairo into PNG and SVG from plain data: a metric
// against an axis with its 95 % band (one line per value of a second axis), and a
// success-rate heat map over two axes.

#include <string>
#include <vector>

#include "video/plot_data.h"

namespace carry::video {

/// Writes PATH_STEM.png and PATH_STEM.svg; returns their paths. Throws std::runtime_error.
std::vector<std::string> write_band_plot(const BandPlot& plot, const std::string& path_stem);
std::vector<std::string> write_heat_map(const HeatMap& map, const std::string& path_stem);

}  // namespace carry::video
