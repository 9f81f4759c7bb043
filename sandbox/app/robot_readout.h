#pragma once
// What the window shows of one robot (the Robot panel, the tooltip): its readings and state.

#include <string>
#include <vector>

#include "sandbox/simulation/simulation.h"

namespace carry::sandbox {

/// Robot `robot`'s mode, force, readings (velocity, heading, scan) and estimates, a line each;
/// none for a robot that is not there.
std::vector<std::string> robot_lines(const Simulation& sim, int robot);

}  // namespace carry::sandbox
