#pragma once
// Writes a Scenario back as a YAML scenario file that `carry run` accepts: every
// value explicit, robots as attachment points, generated obstacles as obstacles.
// The interactive window saves edited courses with it.

#include <string>

#include "sandbox/model/scenario.h"

namespace carry::sandbox {

std::string scenario_yaml(const Scenario& s);
/// scenario_yaml(s) with the comments of s.source (the file it came from) put back above and
/// beside the keys they belonged to (yaml_comments.h). Throws std::runtime_error when the
/// file cannot be written.
void save_scenario(const Scenario& s, const std::string& path);

}  // namespace carry::sandbox
