#pragma once
// H.264 (avc1) MP4 files through OpenCV's FFmpeg backend: yuv420p, which every
// browser, slide deck and chat client plays. The file is finalized on close()
// or destruction, so a run stopped by a signal still leaves a playable video.
// close() checks the file it leaves.

#include <opencv2/core.hpp>
#include <opencv2/videoio.hpp>

#include <stdexcept>
#include <string>

namespace carry::video {

/// The writer cannot be opened or a frame cannot be written.
class VideoError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

class Mp4Writer {
 public:
  /// Throws VideoError with the reason (folder missing, codec unavailable, ...).
  Mp4Writer(const std::string& path, const cv::Size& size, double fps);
  ~Mp4Writer();
  Mp4Writer(const Mp4Writer&) = delete;
  Mp4Writer& operator=(const Mp4Writer&) = delete;

  void write(const cv::Mat& frame);  ///< BGR, exactly the size given
  /// Finalizes the file and reads it back: throws VideoError naming the file when it
  /// does not decode or holds fewer frames than written (OpenCV's writer reports no
  /// failed write, e.g. on a full disk).
  void close();
  int frames() const { return frames_; }
  const std::string& path() const { return path_; }

 private:
  cv::VideoWriter writer_;
  std::string path_;
  cv::Size size_;
  int frames_ = 0;
};

}  // namespace carry::video
