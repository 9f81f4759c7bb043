#include "sandbox/app/view_recording.h"

#include <opencv2/imgproc.hpp>

#include <exception>
#include <iomanip>
#include <sstream>

namespace carry::sandbox {

ViewRecording::ViewRecording(const std::string& path, const cv::Size& size, double t)
    : writer_(path, size, kFps), size_(size), next_t_(t) {}

void ViewRecording::add(const cv::Mat& frame, double t, double speed) {
  if (t + 1e-9 < next_t_) return;
  const cv::Mat* out = &frame;
  if (frame.size() != size_) cv::resize(frame, scaled_, size_, 0, 0, cv::INTER_AREA), out = &scaled_;
  while (t + 1e-9 >= next_t_) {
    writer_.write(*out);
    next_t_ += speed / kFps;
  }
}

std::string ViewRecording::start(std::unique_ptr<ViewRecording>& out, const std::string& path, const cv::Size& size,
                                 double t, double speed) {
  try {
    // H.264 wants even sides; a window resized by hand may have odd ones (its frames are scaled).
    out = std::make_unique<ViewRecording>(path, cv::Size(size.width & ~1, size.height & ~1), t);
    std::ostringstream s;
    s << "recording " << path << " at x" << std::setprecision(3) << speed << " (simulated time)";
    return s.str();
  } catch (const std::exception& e) {
    out.reset();
    return std::string("cannot record: ") + e.what();
  }
}

std::string ViewRecording::stop(std::unique_ptr<ViewRecording>& r) {
  if (!r) return "";
  std::string status;
  try {
    r->close();
    status = "saved " + r->path() + " (" + std::to_string(r->frames()) + " frames)";
  } catch (const std::exception& e) {
    status = std::string("recording failed: ") + e.what();
  }
  r.reset();
  return status;
}

}  // namespace carry::sandbox
