#include "sandbox/app/view_overlay.h"

#include <opencv2/imgproc.hpp>

#include "video/palette.h"

namespace carry::sandbox {

namespace {
constexpr int kFont = cv::FONT_HERSHEY_SIMPLEX;
}

void draw_status_line(cv::Mat& frame, const cv::Rect& v, const std::string& line) {
  const int top = v.y + v.height - kStatusLineHeight;
  cv::rectangle(frame, {v.x, top, v.width, kStatusLineHeight}, cv::Scalar(255, 255, 255), cv::FILLED);
  cv::line(frame, {v.x, top}, {v.x + v.width, top}, cv::Scalar(200, 200, 200), 1);
  cv::Mat world_view = frame(v);
  cv::putText(world_view, line, {8, v.height - 8}, kFont, 0.45, video::palette::kText, 1, cv::LINE_AA);
}

}  // namespace carry::sandbox
