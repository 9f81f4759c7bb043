#pragma once
// What the window draws over the scene: the status line under the world view.

#include <opencv2/core.hpp>

#include <string>

namespace carry::sandbox {

constexpr int kStatusLineHeight = 24;  ///< [px] kept free at the bottom of the world view

/// The status line across the bottom of the viewport `view` (clipped there, never over
/// the charts).
void draw_status_line(cv::Mat& frame, const cv::Rect& view, const std::string& line);

}  // namespace carry::sandbox
