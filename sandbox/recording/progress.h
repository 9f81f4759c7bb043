#pragma once
// A progress bar on stderr for long runs: simulated time, frames, ETA. Silent
// unless stderr is a terminal, so logs and pipes stay clean.

#include <chrono>

namespace carry::sandbox {

class Progress {
 public:
  /// total: simulated seconds; frames: video frames to write (0 for none).
  Progress(double total, int frames);
  ~Progress();
  void update(double t, int frames_done);
  void finish();

 private:
  bool enabled_;
  double total_;
  int frames_;
  bool finished_ = false;
  std::chrono::steady_clock::time_point start_, last_;
};

}  // namespace carry::sandbox
