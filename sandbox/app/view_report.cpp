#include "sandbox/app/view_report.h"
#include "sandbox/simulation/world.h"

#include <iostream>

namespace carry::sandbox {

void ViewReport::widgets(const std::map<std::string, cv::Rect>& rects) {
  if (rects == widgets_) return;
  for (const auto& [name, r] : rects) {
    const auto was = widgets_.find(name);
    if (was == widgets_.end() || was->second != r)
      std::cout << "widget " << name << " " << r.x << " " << r.y << " " << r.width << " " << r.height << "\n";
  }
  for (const auto& [name, r] : widgets_)
    if (!rects.count(name)) std::cout << "widget " << name << " hidden\n";
  widgets_ = rects;
  std::cout.flush();
}

void ViewReport::frame(long frame, const std::string& status, const std::vector<std::string>& hud,
                       const std::string& entry, const std::vector<cv::Point>& robots) {
  if (entry != entry_) std::cout << "frame " << frame << " entry: " << entry << "\n";
  entry_ = entry;
  if (status != status_) {
    std::cout << "frame " << frame << " status: " << status << "\n";
    std::cout << "frame " << frame << " robots:";
    for (const auto& p : robots) std::cout << " " << p.x << "," << p.y;
    std::cout << "\n";
  }
  status_ = status;
  for (std::size_t i = 0; i < hud.size(); ++i)
    if (i >= hud_.size() || hud[i] != hud_[i]) std::cout << "frame " << frame << " HUD: " << hud[i] << "\n";
  hud_ = hud;
  std::cout.flush();  // line by line, so that a script can wait for a state
}

void ViewReport::exit_state(const Simulation& sim, const std::string& status) const {
  const double vd = desired_speed(sim.scenario(), sim.world().time());
  const double speed = sim.world().com_velocity().norm();
  std::cout << "t = " << sim.world().time() << " s, speed " << speed << " m/s, v_des " << vd
            << " m/s, speed error " << 100.0 * (speed - vd) / nominal_speed(sim.scenario()) << " %, status: " << status
            << "\n";
}

TextEntry::Outcome TextEntry::key(bool escape, bool character, char c) {
  if (escape) {
    active_ = false;
    return Outcome::Cancelled;
  }
  if (!character) return Outcome::Typing;
  if (c == '\r' || c == '\n') {
    active_ = false;
    return Outcome::Entered;
  }
  if (c == '\b' || c == 127) {
    if (!text_.empty()) text_.pop_back();
  } else if (c >= 32 && c < 127) {
    text_ += c;
  }
  return Outcome::Typing;
}

}  // namespace carry::sandbox
