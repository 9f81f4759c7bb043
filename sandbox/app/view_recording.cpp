#include "sandbox/app/view_recording.h"

namespace carry::sandbox {

ViewRecording::ViewRecording(const std::string& path, const cv::Size& size, double t)
    : writer_(path, size, kFps), next_t_(t) {}

void ViewRecording::add(const cv::Mat& frame, double t, double speed) {
  while (t + 1e-9 >= next_t_) {
    writer_.write(frame);
    next_t_ += speed / kFps;
  }
}

}  // namespace carry::sandbox
