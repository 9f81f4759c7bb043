#pragma once
// A planning problem for the payload's footprint among static obstacles, and
// the plan: a polyline for the system's centre of mass and its goal lines.

#include <Eigen/Core>
#include <cstdint>
#include <stdexcept>
#include <string>
#include <vector>

#include "obstacles/obstacle.h"

namespace carry::planning {

/// What must stay clear of the obstacles: the payload box and the robots' discs,
/// at the payload's initial orientation (the controller holds it), grown by a margin.
struct Footprint {
  Eigen::Vector2d payload_size{2.0, 0.8944};   ///< [m]
  double angle = 0.0;                          ///< payload orientation [rad]
  std::vector<Eigen::Vector2d> robots;         ///< attachment points, payload frame [m]
  double robot_radius = 0.03;                  ///< [m]
  Eigen::Vector2d com_local{0.0, 0.0};         ///< system centre of mass, payload frame [m]
  double clearance = 0.3;                      ///< margin added all round [m], >= 0
};

struct PlannerConfig {
  std::string planner = "rrtconnect";  ///< see planner_names()
  double time_limit = 5.0;             ///< wall-clock budget [s], > 0
  long iterations = 0;                 ///< planner iterations budget; 0: the time budget alone
  std::uint32_t seed = 1;              ///< ompl::RNG::setSeed, once per process
  bool simplify = true;                ///< shortcut and drop vertices (deterministic passes)
  bool explicit_bounds = false;        ///< the map is bounds_min..bounds_max; else fitted
  Eigen::Vector2d bounds_min{0, 0}, bounds_max{0, 0};  ///< [m] for the centre of mass
  double resolution = 0.02;            ///< motions are checked every this many metres
};

struct PlanningProblem {
  Footprint footprint;
  std::vector<obstacles::ObstacleDef> obstacles;
  Eigen::Vector2d start{0, 0}, goal{0, 0};  ///< centre of mass [m]
  PlannerConfig config;
};

struct Segment {
  Eigen::Vector2d heading = Eigen::Vector2d::UnitX();  ///< unit
  double length = 0.0;                                 ///< [m]
};

struct Plan {
  std::string planner;
  std::vector<Eigen::Vector2d> polyline;  ///< centre of mass, start to goal [m]
  std::vector<Segment> segments;          ///< its goal lines
  double length = 0.0;                    ///< [m]
  double seconds = 0.0;                   ///< planning wall time [s]
  std::size_t raw_states = 0;             ///< states before simplification
  Eigen::Vector2d bounds_min{0, 0}, bounds_max{0, 0};
};

class PlanningError : public std::runtime_error {
 public:
  enum class Kind { StartInCollision, GoalInCollision, GoalOffMap, NoExactSolution, BadPlanner, Interrupted };
  PlanningError(Kind kind, const std::string& what) : std::runtime_error(what), kind_(kind) {}
  Kind kind() const { return kind_; }
  /// A problem of the scenario (2) rather than of the search (1).
  bool input_error() const { return kind_ != Kind::NoExactSolution && kind_ != Kind::Interrupted; }

 private:
  Kind kind_;
};

/// The planners offered: rrtconnect (default), rrt, rrtstar, informedrrtstar, prmstar,
/// lazyprmstar, fmt. (Not BIT* or KPIECE1: Debian's OMPL 1.5.2 aborts in them, see planner.cpp.)
const std::vector<std::string>& planner_names();

/// Segments (heading, length) of a polyline; zero-length pieces are dropped.
std::vector<Segment> goal_lines(const std::vector<Eigen::Vector2d>& polyline);

}  // namespace carry::planning
