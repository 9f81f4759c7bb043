#pragma once
// A recording made in the window (key m), at the simulated time scale as carry run
// --video does: a frame per 1/30 of `speed` simulated seconds, so that it plays at the
// speed it was watched. A frame drawn late is written as often as its time needs;
// paused stretches add nothing. The file keeps the size it was started at, each side made
// even (H.264): frames of another size (an odd side, a window resized since) are scaled to it.

#include <opencv2/core.hpp>

#include <memory>
#include <string>

#include "video/mp4_writer.h"

namespace carry::sandbox {

class ViewRecording {
 public:
  static constexpr double kFps = 30.0;  ///< frames per second of video

  /// Throws video::VideoError when the file cannot be opened. t: the simulated time now [s].
  ViewRecording(const std::string& path, const cv::Size& size, double t);

  /// The frame drawn at simulated time t, watched at `speed` simulated s per wall s.
  void add(const cv::Mat& frame, double t, double speed);
  /// The run restarted at t (r): the next frame is due then.
  void restart_at(double t) { next_t_ = t; }

  /// A recording into `out` at `path`, watched at `speed`; returns the status line (where it
  /// records, or why it cannot, `out` then empty).
  static std::string start(std::unique_ptr<ViewRecording>& out, const std::string& path, const cv::Size& size, double t,
                           double speed);
  /// Closes `r` (if any) and empties it; returns the status line (frames saved, or why not).
  static std::string stop(std::unique_ptr<ViewRecording>& r);

  /// Finalizes the file and checks it (video::VideoError if it does not decode).
  void close() { writer_.close(); }
  const std::string& path() const { return writer_.path(); }
  int frames() const { return writer_.frames(); }

 private:
  video::Mp4Writer writer_;
  cv::Size size_;
  cv::Mat scaled_;  // a frame of another size, scaled to size_
  double next_t_;   // the simulated time of the next frame [s]
};

}  // namespace carry::sandbox
