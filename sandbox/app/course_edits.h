#pragma once
// What the window does to a course when the user edits it, and its key help.

#include <Eigen/Core>
#include <string>
#include <utility>
#include <vector>

#include "obstacles/obstacle.h"

namespace carry::sandbox {

/// A box or a circle of the given size [m] centred at `at` [m].
obstacles::ObstacleDef new_obstacle(const Eigen::Vector2d& at, bool box, double size);
/// Moves an obstacle (its centre and its points) by `by` [m].
void translate(obstacles::ObstacleDef& o, const Eigen::Vector2d& by);
/// The window's controls: (keys, what they do), in the order the help lists them.
const std::vector<std::pair<std::string, std::string>>& viewer_help();

}  // namespace carry::sandbox
