#pragma once
// What the window does to a course when the user edits it, and its key help.

#include <Eigen/Core>
#include <string>
#include <utility>
#include <vector>

#include "obstacles/obstacle.h"
#include "sandbox/model/scenario.h"

namespace carry::sandbox {

/// A box or a circle of the given size [m] centred at `at` [m].
obstacles::ObstacleDef new_obstacle(const Eigen::Vector2d& at, bool box, double size);
/// Moves an obstacle (its centre and its points) by `by` [m].
void translate(obstacles::ObstacleDef& o, const Eigen::Vector2d& by);
/// Switches the avoidance law on or off; on, the range scan too (reaching as far as the law
/// needs). Returns the status line.
std::string toggle_avoidance(Scenario& s);
/// Writes the edited scenario to `path` without its planned route (planned again when it
/// runs). Returns the status line: saved, or why not.
std::string save_edited(const Scenario& s, const std::string& path);
/// The window's controls: (keys, what they do), in the order the help lists them.
const std::vector<std::pair<std::string, std::string>>& viewer_help();

}  // namespace carry::sandbox
