#pragma once
// The paper-style figures of figures.h again as vector graphics, SVG and PDF, drawn with
// cairo: the same data, with the symbols written as symbols (σ, θ, ω, â, μ).

#include <string>
#include <vector>

#include "video/figures.h"

namespace carry::video {

/// Writes snapshots, timeseries and estimates as .svg and .pdf into `dir` (which must
/// exist); returns the paths. Throws std::runtime_error when a file cannot be written.
std::vector<std::string> write_vector_figures(const FigureData& data, const std::string& dir);

}  // namespace carry::video
