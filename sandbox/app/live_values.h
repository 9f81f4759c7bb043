#pragma once
// The values the window changes while a run goes on (sliders, and `e` NAME=VALUE): which
// they are, how they are listed, and the checked change of one of them by name.

#include <string>
#include <vector>

#include "sandbox/model/scenario.h"

namespace carry::sandbox {

/// The names `e` accepts: k, k_i, gamma, v_des, mu_f, mu_v, gain, influence.
const std::vector<std::string>& live_value_names();

/// Sets NAME=VALUE in `s` (gamma sets all four entries; influence widens the sensor's range
/// to hold it). Returns "" when set, else why not (unknown name, not a number, out of range),
/// leaving `s` as it was.
std::string set_live_value(Scenario& s, const std::string& assignment);

/// Each live value of `s` in its units, for the controls window.
std::vector<std::string> live_values_text(const Scenario& s);

}  // namespace carry::sandbox
