#pragma once
// What the window does to a course and a scenario when the user edits them, and its key help.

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
/// "" when a scenario file of `s` would load, else the loader's message ("the window:LINE:COL:
/// key: ..."): what Save writes must be a file carry run accepts.
std::string file_problem(const Scenario& s);
/// What makes `after` a file that would not load where `before` would (or would for another
/// reason): the refusal of an edit; "" when the edit adds no problem.
std::string edit_problem(const Scenario& before, const Scenario& after);
/// Whether going from `before` to `after` changes a value a law reads only at its start
/// (a parameter declared live: false, such as theta0): the run starts again with it.
bool restarts_run(const Scenario& before, const Scenario& after);
/// The window's controls: (keys, what they do), in the order the help lists them.
const std::vector<std::pair<std::string, std::string>>& viewer_help();

}  // namespace carry::sandbox
