#include "sandbox/app/view_report.h"
#include "sandbox/simulation/world.h"

#include <iostream>

namespace carry::sandbox {

void ViewReport::controls(const std::vector<LiveValue>& values, std::size_t text_lines) const {
  std::cout << "controls: " << values.size() << " sliders (";
  for (std::size_t i = 0; i < values.size(); ++i) std::cout << (i ? " " : "") << values[i].name;
  std::cout << "), " << text_lines << " text lines" << std::endl;
}

void ViewReport::frame(long frame, const std::string& status, const std::vector<std::string>& hud,
                       const std::string& entry) {
  if (entry != entry_) std::cout << "frame " << frame << " entry: " << entry << "\n";
  entry_ = entry;
  if (status != status_) std::cout << "frame " << frame << " status: " << status << "\n";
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
