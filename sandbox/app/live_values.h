#pragma once
// The values `e` NAME=VALUE changes in the window while a run goes on: the task's speed, the
// floor's coefficients, and every live parameter the chosen control and avoidance laws
// declare (agents/parameters.h), with their units and the checked change of one. Made from
// the scenario, so that another law brings its own. (The panels edit the tables directly.)

#include <string>
#include <vector>

#include "sandbox/model/scenario.h"

namespace carry::sandbox {

struct LiveValue {
  std::string path;   ///< the scenario key: task.v_des, controller.k, avoidance.firas.gain
  std::string name;   ///< what `e` takes and the status line says: the key alone when no other has it
  std::string unit;   ///< "m/s"; "" for a pure number
  double value;       ///< in the scenario (a vector parameter: its first entry; `e` sets all)
};

/// Every live value of `s`: task, floor, controller, avoidance.
std::vector<LiveValue> live_values(const Scenario& s);

/// Sets the live value `name` (its name or path) to v in `s` (a vector parameter: every entry;
/// a distance the sensor must reach widens the sensor's range to hold it). Returns "" when
/// set, else why not (unknown name, out of range), leaving `s` as it was.
std::string set_live_value(Scenario& s, const std::string& name, double v);
/// The same from the text NAME=VALUE (also "not a finite number").
std::string set_live_value(Scenario& s, const std::string& assignment);

/// The names `e` takes, joined by ", ", for prompts and messages.
std::string live_value_names(const Scenario& s);

}  // namespace carry::sandbox
