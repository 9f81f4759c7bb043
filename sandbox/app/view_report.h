#pragma once
// `carry view --report-state`: what a user saw, as text on stdout, line by line, so that a
// script (the Xvfb tests) can wait for a state instead of a time: where the widgets are, each
// drawn frame's changed status and HUD lines, and the run's state on exit.

#include <opencv2/core.hpp>

#include <map>
#include <string>
#include <vector>

#include "sandbox/app/live_values.h"
#include "sandbox/simulation/simulation.h"

namespace carry::sandbox {

class ViewReport {
 public:
  /// "widget NAME X Y W H" for each panel widget new or moved since the last call (window
  /// pixels), and "widget NAME hidden" for one no longer drawn.
  void widgets(const std::map<std::string, cv::Rect>& rects);
  /// The status and HUD lines of frame `frame` that differ from the last frame's, and the
  /// text typed after `e` when it changed ("frame N entry: v_des=0.1").
  /// With a changed status also where the robots are drawn ("frame N robots: X,Y X,Y ...",
  /// window pixels), for a script to click one.
  void frame(long frame, const std::string& status, const std::vector<std::string>& hud, const std::string& entry,
             const std::vector<cv::Point>& robots);
  /// "t = T s, speed V m/s, v_des D m/s, speed error E %, status: S".
  void exit_state(const Simulation& sim, const std::string& status) const;

 private:
  std::string status_;             // the last frame's status line
  std::vector<std::string> hud_;   // and HUD
  std::string entry_;              // and typed entry
  std::map<std::string, cv::Rect> widgets_;  // as last reported
};

/// The text typed after `e` (NAME=VALUE): keys add to it until Enter or Esc.
class TextEntry {
 public:
  bool active() const { return active_; }
  const std::string& text() const { return text_; }
  void start() { active_ = true, text_.clear(); }
  enum class Outcome { Typing, Entered, Cancelled };
  /// One key: a printable character, backspace, Enter or Esc (kind as video::KeyPress's).
  Outcome key(bool escape, bool character, char c);

 private:
  bool active_ = false;
  std::string text_;
};

}  // namespace carry::sandbox
