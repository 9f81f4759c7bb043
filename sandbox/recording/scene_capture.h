#pragma once
// What the renderer and the figures see of a Simulation: plain views built here,
// so video/ never needs Box2D or the simulation itself.

#include <Eigen/Core>
#include <vector>

#include "sandbox/simulation/simulation.h"
#include "video/scene.h"

namespace carry::sandbox {

/// Builds SceneViews of one simulation; the obstacle outlines are made once.
class SceneCapture {
 public:
  explicit SceneCapture(const Scenario& scenario);
  /// The state now, as the renderer draws it; `selected` (a robot, or -1) gets every ray's end.
  video::SceneView operator()(const Simulation& sim, int selected = -1) const;

 private:
  std::shared_ptr<const std::vector<video::ObstacleView>> obstacles_;
  std::shared_ptr<const std::vector<video::PatchView>> patches_;
};

/// Per robot a_if^ - a_if with a_if = mu_f m g e_v / N (equal shares, world frame).
std::vector<Eigen::Vector2d> coulomb_errors(const Simulation& sim);

/// A force the video draws as a 35 px arrow: a robot's share of the floor's resistance [N].
double typical_robot_force(const Scenario& scenario);

}  // namespace carry::sandbox
