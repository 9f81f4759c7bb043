#pragma once
// Planning a scenario's route: the OMPL problem of its course and footprint,
// and the scenario with the planned goal lines in place.

#include <Eigen/Core>
#include <atomic>
#include <string>
#include <vector>

#include "planning/planning_problem.h"
#include "sandbox/model/scenario.h"
#include "sandbox/recording/summary_json.h"

namespace carry::sandbox {

class Drawing;  // drawing.h

/// The planning problem of a scenario: footprint at the initial orientation,
/// from the system's centre of mass at the start to task.goal.
planning::PlanningProblem planning_problem(const Scenario& s);

/// Plans (throws planning::PlanningError; Kind::Interrupted once *stop is set) and returns the plan.
planning::Plan plan_route(const Scenario& s, const std::atomic<bool>* stop = nullptr);

/// The scenario with task.route set to the plan's polyline.
Scenario with_route(const Scenario& s, const planning::Plan& plan);

/// The plan as JSON: planner, time, length, polyline and goal lines.
Json plan_json(const planning::Plan& plan);

/// Writes plan.json, and plan.png when given a drawing, into dir; returns their paths.
std::vector<std::string> write_plan(const Scenario& s, const planning::Plan& plan, const std::string& dir,
                                    const Drawing* drawing);

}  // namespace carry::sandbox
