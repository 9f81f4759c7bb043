#pragma once
// Figures equivalent to the paper's, drawn once with cairo as PNG, SVG and PDF (the symbols
// as symbols: sigma, theta, omega, a-hat): snapshots of payload and robots over
// time (Figs. 3, 6), the time series of sigma, s, theta, omega (Figs. 4, 7), and
// the errors of the robots' Coulomb estimates (Figs. 5, 8) with the team's viscous estimate.

#include <string>
#include <vector>

#include "video/figure_data.h"

namespace carry::video {

/// Writes the map with obstacles, the path, its vertices and the footprint along it
/// (plan_figure.cpp).
void write_plan_png(const PlanFigureData& data, const std::string& path);

/// Writes snapshots, timeseries and estimates into `dir` (which must exist), each as PNG,
/// SVG and PDF (figures.cpp); returns their paths. Throws std::runtime_error when a file
/// cannot be written.
std::vector<std::string> write_figures(const FigureData& data, const std::string& dir);

}  // namespace carry::video
