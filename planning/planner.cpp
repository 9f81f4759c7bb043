#include "planning/planner.h"

#include <ompl/base/objectives/PathLengthOptimizationObjective.h>
#include <ompl/base/spaces/RealVectorStateSpace.h>
#include <ompl/geometric/PathSimplifier.h>
#include <ompl/geometric/SimpleSetup.h>
#include <ompl/geometric/planners/fmt/FMT.h>
#include <ompl/geometric/planners/prm/LazyPRMstar.h>
#include <ompl/geometric/planners/prm/PRMstar.h>
#include <ompl/geometric/planners/rrt/InformedRRTstar.h>
#include <ompl/geometric/planners/rrt/RRT.h>
#include <ompl/geometric/planners/rrt/RRTConnect.h>
#include <ompl/geometric/planners/rrt/RRTstar.h>
#include <ompl/util/Console.h>
#include <ompl/util/RandomNumbers.h>

#include <atomic>
#include <chrono>
#include <cmath>
#include <mutex>
#include <sstream>

#include "planning/footprint_checker.h"

namespace carry::planning {

namespace ob = ompl::base;
namespace og = ompl::geometric;

const std::vector<std::string>& planner_names() {
  // BIT* and KPIECE1 are not offered: Debian's OMPL 1.5.2 aborts inside them on
  // an Eigen 3.4 assertion (DenseBase::resize), BIT* at its first informed sample,
  // KPIECE1 in its default projection (both seen 2026-12-12).
  static const std::vector<std::string> names = {"rrtconnect", "rrt",         "rrtstar", "informedrrtstar",
                                                 "prmstar",    "lazyprmstar", "fmt"};
  return names;
}

std::vector<Segment> goal_lines(const std::vector<Eigen::Vector2d>& polyline) {
  std::vector<Segment> out;
  for (std::size_t i = 0; i + 1 < polyline.size(); ++i) {
    const Eigen::Vector2d d = polyline[i + 1] - polyline[i];
    if (d.norm() < 1e-9) continue;
    out.push_back({d.normalized(), d.norm()});
  }
  return out;
}

namespace {

ob::PlannerPtr make_planner(const std::string& name, const ob::SpaceInformationPtr& si) {
  if (name == "rrtconnect") return std::make_shared<og::RRTConnect>(si);
  if (name == "rrt") return std::make_shared<og::RRT>(si);
  if (name == "rrtstar") return std::make_shared<og::RRTstar>(si);
  if (name == "informedrrtstar") return std::make_shared<og::InformedRRTstar>(si);
  if (name == "prmstar") return std::make_shared<og::PRMstar>(si);
  if (name == "lazyprmstar") return std::make_shared<og::LazyPRMstar>(si);
  if (name == "fmt") return std::make_shared<og::FMT>(si);
  std::string list;
  for (const auto& n : planner_names()) list += (list.empty() ? "" : ", ") + n;
  throw PlanningError(PlanningError::Kind::BadPlanner, "unknown planner '" + name + "' (one of: " + list + ")");
}

std::string point(const Eigen::Vector2d& p) {
  std::ostringstream s;
  s << "(" << p.x() << ", " << p.y() << ")";
  return s.str();
}

void seed_once(std::uint32_t seed) {
  // OMPL seeds each RNG it creates from one generator; that generator can be
  // seeded once per process, before the first RNG exists.
  static std::once_flag once;
  std::call_once(once, [&] {
    ompl::msg::setLogLevel(ompl::msg::LOG_WARN);
    ompl::RNG::setSeed(seed);
  });
}

}  // namespace

Plan plan(const PlanningProblem& p, const std::atomic<bool>* stop) {
  const auto& cfg = p.config;
  if (!(cfg.time_limit > 0.0)) throw PlanningError(PlanningError::Kind::BadPlanner, "the time budget must be > 0");
  seed_once(cfg.seed);
  const FootprintChecker checker(p);

  // The map: given, or fitted around start, goal and obstacles.
  Eigen::Vector2d lo = p.start.cwiseMin(p.goal), hi = p.start.cwiseMax(p.goal);
  for (const auto& o : p.obstacles) {
    Eigen::Vector2d a, b;
    obstacles::bounds(o, a, b);
    lo = lo.cwiseMin(a);
    hi = hi.cwiseMax(b);
  }
  const double margin = 3.0 + 0.5 * p.footprint.payload_size.norm() + p.footprint.clearance;
  lo -= Eigen::Vector2d::Constant(margin);
  hi += Eigen::Vector2d::Constant(margin);
  if (cfg.explicit_bounds) {
    lo = cfg.bounds_min;
    hi = cfg.bounds_max;
    for (const auto& [name, q] : {std::pair{"start", p.start}, std::pair{"goal", p.goal}})
      if ((q.array() < lo.array()).any() || (q.array() > hi.array()).any())
        throw PlanningError(PlanningError::Kind::GoalOffMap, std::string("the ") + name + " " + point(q) +
                                                                 " is off the map " + point(lo) + " to " + point(hi));
  }
  if (!checker.valid(p.start))
    throw PlanningError(PlanningError::Kind::StartInCollision,
                        "the start " + point(p.start) + " is in collision: the footprint grown by the clearance of " +
                            std::to_string(p.footprint.clearance) + " m touches an obstacle");
  if (!checker.valid(p.goal))
    throw PlanningError(PlanningError::Kind::GoalInCollision,
                        "the goal " + point(p.goal) + " is in collision: the footprint there touches an obstacle");

  auto space = std::make_shared<ob::RealVectorStateSpace>(2);
  ob::RealVectorBounds bounds(2);
  for (int k = 0; k < 2; ++k) {
    bounds.setLow(k, lo(k));
    bounds.setHigh(k, hi(k));
  }
  space->setBounds(bounds);
  og::SimpleSetup ss(space);
  auto at = [](const ob::State* s) {
    const auto* v = s->as<ob::RealVectorStateSpace::StateType>();
    return Eigen::Vector2d(v->values[0], v->values[1]);
  };
  ss.setStateValidityChecker([&](const ob::State* s) { return checker.valid(at(s)); });
  ss.getSpaceInformation()->setStateValidityCheckingResolution(cfg.resolution / space->getMaximumExtent());
  ob::ScopedState<> start(space), goal(space);
  start[0] = p.start.x();
  start[1] = p.start.y();
  goal[0] = p.goal.x();
  goal[1] = p.goal.y();
  ss.setStartAndGoalStates(start, goal, 1e-6);
  ss.setOptimizationObjective(std::make_shared<ob::PathLengthOptimizationObjective>(ss.getSpaceInformation()));
  ss.setPlanner(make_planner(cfg.planner, ss.getSpaceInformation()));
  ss.setup();

  const auto t0 = std::chrono::steady_clock::now();
  std::atomic<long> iterations{0};
  const auto deadline = t0 + std::chrono::duration_cast<std::chrono::steady_clock::duration>(
                                 std::chrono::duration<double>(cfg.time_limit));
  const ob::PlannerTerminationCondition ptc([&] {
    if (stop && stop->load(std::memory_order_relaxed)) return true;  // the user's signal
    if (cfg.iterations > 0 && ++iterations > cfg.iterations) return true;
    return std::chrono::steady_clock::now() > deadline;
  });
  const ob::PlannerStatus status = ss.solve(ptc);
  if (stop && stop->load()) throw PlanningError(PlanningError::Kind::Interrupted, "interrupted while planning");
  if (status != ob::PlannerStatus::EXACT_SOLUTION || !ss.haveExactSolutionPath()) {
    std::ostringstream msg;
    msg << "no collision-free path from " << point(p.start) << " to " << point(p.goal) << " found by "
        << cfg.planner << " within " << cfg.time_limit << " s" << (cfg.iterations > 0 ? " or " + std::to_string(cfg.iterations) + " iterations" : "")
        << " (" << status.asString() << "); an approximate path is never followed. The goal may be unreachable "
        << "for the footprint with its clearance, or the budget too small";
    throw PlanningError(PlanningError::Kind::NoExactSolution, msg.str());
  }
  og::PathGeometric path = ss.getSolutionPath();
  Plan out;
  out.raw_states = path.getStateCount();
  if (cfg.simplify) {
    // Rounds of fixed-count passes (no time budget, so the result repeats) until a
    // round shortens the path by less than a millimetre.
    og::PathSimplifier simplifier(ss.getSpaceInformation(), ss.getGoal());
    for (int round = 0; round < 20; ++round) {
      const double before = path.length();
      simplifier.reduceVertices(path);
      simplifier.shortcutPath(path);
      simplifier.reduceVertices(path);
      if (before - path.length() < 1e-3) break;
    }
  }
  out.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  out.planner = cfg.planner;
  for (std::size_t i = 0; i < path.getStateCount(); ++i) out.polyline.push_back(at(path.getState(i)));
  out.segments = goal_lines(out.polyline);
  for (const auto& s : out.segments) out.length += s.length;
  out.bounds_min = lo;
  out.bounds_max = hi;
  return out;
}

}  // namespace carry::planning
