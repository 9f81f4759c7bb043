#include "sandbox/app/view_overlay.h"

#include <opencv2/imgproc.hpp>

#include "sandbox/app/course_edits.h"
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

void draw_help(cv::Mat& frame, const cv::Rect& v) {
  const auto& help = viewer_help();
  const int rows = (static_cast<int>(help.size()) + 1) / 2, col = (v.width - 60) / 2;
  const cv::Rect box(v.x + 30, v.y + 120, v.width - 60, 36 + 20 * rows);
  cv::Mat roi = frame(box & cv::Rect(0, 0, frame.cols, frame.rows));
  roi = 0.1 * roi + 0.9 * cv::Scalar(255, 255, 255);
  cv::rectangle(frame, box, cv::Scalar(120, 120, 120), 1);
  cv::putText(frame, "carry view - controls", {box.x + 12, box.y + 20}, kFont, 0.5, video::palette::kText, 1, cv::LINE_AA);
  for (std::size_t i = 0; i < help.size(); ++i) {
    const int x = box.x + 12 + col * static_cast<int>(i / rows), y = box.y + 42 + 20 * static_cast<int>(i % rows);
    cv::putText(frame, help[i].first, {x, y}, kFont, 0.42, video::palette::kRouteActive, 1, cv::LINE_AA);
    cv::putText(frame, help[i].second, {x + 150, y}, kFont, 0.42, video::palette::kText, 1, cv::LINE_AA);
  }
}

}  // namespace carry::sandbox
