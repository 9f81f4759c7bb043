#pragma once
// What the Box2D world is built from, in the manner of Box2D's definition structs:
// the bodies, the floor, the obstacles and the solver's settings. A Scenario gives
// one (world_def); code that embeds carry can fill one in directly.

#include <vector>

#include "obstacles/obstacle.h"
#include "sandbox/model/bodies.h"

namespace carry::sandbox {

struct Scenario;

struct WorldDef {
  PayloadDef payload;
  RobotsDef robots;  ///< robots.attach must not be empty
  FloorDef floor;
  std::vector<obstacles::ObstacleDef> obstacles;
  double dt = 0.002;                          ///< physics step [s], > 0
  Attachment attachment = Attachment::Weld;
  int velocity_iterations = 8;                ///< Box2D solver iterations, >= 1
  int position_iterations = 3;                ///< Box2D solver iterations, >= 0
  /// Rays are cast in this world (range sensing): a rigid team's robot discs, which stop
  /// them, are made even where there is no obstacle for them to touch.
  bool rays_cast = false;
};

/// The world of a scenario.
WorldDef world_def(const Scenario& scenario);

}  // namespace carry::sandbox
