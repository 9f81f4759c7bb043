#include "sandbox/recording/progress.h"

#include <unistd.h>

#include <algorithm>
#include <cstdio>

namespace carry::sandbox {

Progress::Progress(double total, int frames)
    : enabled_(isatty(STDERR_FILENO) == 1), total_(total), frames_(frames),
      start_(std::chrono::steady_clock::now()), last_(start_) {}

Progress::~Progress() { finish(); }

void Progress::update(double t, int frames_done) {
  if (!enabled_ || finished_) return;
  const auto now = std::chrono::steady_clock::now();
  if (now - last_ < std::chrono::milliseconds(100)) return;
  last_ = now;
  const double f = std::clamp(t / total_, 0.0, 1.0);
  const double elapsed = std::chrono::duration<double>(now - start_).count();
  const double eta = f > 1e-6 ? elapsed * (1.0 - f) / f : 0.0;
  constexpr int kWidth = 30;
  char bar[kWidth + 1];
  const int full = static_cast<int>(f * kWidth);
  for (int i = 0; i < kWidth; ++i) bar[i] = i < full ? '#' : '.';
  bar[kWidth] = '\0';
  if (frames_ > 0)
    std::fprintf(stderr, "\r[%s] %3.0f%%  t %.1f/%.1f s  frames %d/%d  ETA %.0f s ", bar, 100 * f, t, total_,
                 frames_done, frames_, eta);
  else
    std::fprintf(stderr, "\r[%s] %3.0f%%  t %.1f/%.1f s  ETA %.0f s ", bar, 100 * f, t, total_, eta);
  std::fflush(stderr);
}

void Progress::finish() {
  if (!enabled_ || finished_) return;
  finished_ = true;
  std::fprintf(stderr, "\r%*s\r", 90, "");
  std::fflush(stderr);
}

}  // namespace carry::sandbox
