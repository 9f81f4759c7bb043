#pragma once
// Exact validity of a footprint position: Box2D's b2TestOverlap of the grown
// footprint against every obstacle the broadphase puts near it.

#include <box2d/box2d.h>

#include <Eigen/Core>
#include <memory>
#include <vector>

#include "obstacles/obstacle_fixtures.h"
#include "planning/planning_problem.h"

namespace carry::planning {

class FootprintChecker {
 public:
  explicit FootprintChecker(const PlanningProblem& problem);
  /// Whether the footprint with its centre of mass at `com` touches no obstacle.
  bool valid(const Eigen::Vector2d& com) const;
  /// Whether the straight motion a -> b stays valid, checked every `step` metres.
  bool motion_valid(const Eigen::Vector2d& a, const Eigen::Vector2d& b, double step) const;

 private:
  std::unique_ptr<b2World> world_;  // obstacles only, static, for the broadphase
  std::vector<std::unique_ptr<b2Shape>> shapes_;  // the grown footprint, payload frame
  Footprint fp_;
  double reach_ = 0.0;  // footprint radius around the payload centre, for the query box
};

}  // namespace carry::planning
