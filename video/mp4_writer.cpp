#include "video/mp4_writer.h"

#include <cerrno>
#include <cstdio>
#include <cstring>
#include <filesystem>

namespace carry::video {

Mp4Writer::Mp4Writer(const std::string& path, const cv::Size& size, double fps)
    : path_(path), size_(size) {
  namespace fs = std::filesystem;
  if (!(fps > 0.0) || fps > 240.0) throw VideoError(path + ": frame rate must be in (0, 240], got " + std::to_string(fps));
  if (size.width < 16 || size.height < 16 || size.width % 2 || size.height % 2)
    throw VideoError(path + ": H.264 needs an even frame size of at least 16x16, got " +
                     std::to_string(size.width) + "x" + std::to_string(size.height));
  const fs::path parent = fs::path(path).parent_path();
  if (!parent.empty() && !fs::is_directory(parent))
    throw VideoError(path + ": the folder " + parent.string() + " does not exist");
  // OpenCV says nothing about why a writer fails; check we can create the file first.
  if (std::FILE* f = std::fopen(path.c_str(), "wb")) {
    std::fclose(f);
  } else {
    throw VideoError(path + ": cannot write: " + std::strerror(errno));
  }
  writer_.open(path, cv::CAP_FFMPEG, cv::VideoWriter::fourcc('a', 'v', 'c', '1'), fps, size, true);
  if (!writer_.isOpened())
    throw VideoError(path + ": cannot open an H.264 (avc1) MP4 writer: OpenCV's FFmpeg backend "
                            "or its libx264 encoder is missing (Debian: libopencv-videoio-dev, "
                            "libavcodec with libx264)");
}

void Mp4Writer::write(const cv::Mat& frame) {
  if (!writer_.isOpened()) throw VideoError(path_ + ": the writer is closed");
  if (frame.size() != size_ || frame.type() != CV_8UC3)
    throw VideoError(path_ + ": frame of the wrong size or type");
  writer_.write(frame);
  ++frames_;
}

Mp4Writer::~Mp4Writer() {
  if (writer_.isOpened()) writer_.release();  // no check: a destructor must not throw
}

void Mp4Writer::close() {
  if (!writer_.isOpened()) return;
  writer_.release();
  std::error_code ec;
  const auto bytes = std::filesystem::file_size(path_, ec);
  if (ec || bytes == 0) throw VideoError(path_ + ": the video was not written (" + (ec ? ec.message() : "empty file") + ")");
  if (frames_ == 0) return;  // nothing to decode
  cv::VideoCapture check(path_, cv::CAP_FFMPEG);
  const double frames = check.isOpened() ? check.get(cv::CAP_PROP_FRAME_COUNT) : -1.0;
  if (!(frames >= frames_))
    throw VideoError(path_ + ": the video does not decode" +
                     (frames >= 0 ? " whole (" + std::to_string(static_cast<long long>(frames)) + " of " +
                                        std::to_string(frames_) + " frames)"
                                  : std::string()) +
                     "; is the disk full?");
}

}  // namespace carry::video
