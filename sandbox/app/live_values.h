#pragma once
// The values the window changes while a run goes on (its sliders, and `e` NAME=VALUE):
// which they are, their slider ranges, how they are listed, and the checked change of one.

#include <string>
#include <vector>

#include "sandbox/model/scenario.h"

namespace carry::sandbox {

struct LiveValue {
  const char* name;    ///< as typed after e: k, k_i, gamma, v_des, mu_f, mu_v, gain, influence
  const char* label;   ///< the slider's
  double lo, hi;       ///< the slider's range (a file's value outside it widens it)
  bool zero_ok;        ///< >= 0 rather than > 0
  double (*get)(const Scenario&);
};

/// Every live value, in the controls window's order.
const std::vector<LiveValue>& live_values();

/// The names `e` accepts: k, k_i, gamma, v_des, mu_f, mu_v, gain, influence.
const std::vector<std::string>& live_value_names();

/// Sets the live value `name` to v in `s` (gamma sets all four entries; influence widens
/// the sensor's range to hold it). Returns "" when set, else why not (unknown name, out of
/// range), leaving `s` as it was.
std::string set_live_value(Scenario& s, const std::string& name, double v);
/// The same from the text NAME=VALUE (also "not a finite number").
std::string set_live_value(Scenario& s, const std::string& assignment);

/// Each live value of `s` in its units, for the controls window.
std::vector<std::string> live_values_text(const Scenario& s);

}  // namespace carry::sandbox
