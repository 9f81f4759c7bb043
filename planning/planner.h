#pragma once
// The OMPL adapter: the footprint's centre of mass in a bounded plane
// (RealVectorStateSpace(2)), validity from FootprintChecker, the planner chosen
// by name, a time or iteration budget, ompl::RNG::setSeed so a plan repeats,
// deterministic simplification. An approximate solution is refused.

#include <atomic>
#include "planning/planning_problem.h"

namespace carry::planning {

/// Throws PlanningError (start or goal in collision, goal off the map, no exact
/// solution within the budget, unknown planner).
/// Stops early, with PlanningError::Kind::Interrupted, once *stop is set (a signal).
Plan plan(const PlanningProblem& problem, const std::atomic<bool>* stop = nullptr);

}  // namespace carry::planning
