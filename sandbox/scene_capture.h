#pragma once
// What the renderer and the figures see of a Simulation: plain views built here,
// so video/ never needs Box2D or the simulation itself.

#include <Eigen/Core>
#include <vector>

#include "sandbox/simulation.h"
#include "video/figures.h"
#include "video/scene.h"

namespace carry::sandbox {

/// Builds SceneViews of one simulation; the obstacle outlines are made once.
class SceneCapture {
 public:
  explicit SceneCapture(const Scenario& scenario);
  /// The state now, as the renderer draws it.
  video::SceneView operator()(const Simulation& sim) const;

 private:
  std::shared_ptr<const std::vector<video::ObstacleView>> obstacles_;
};

/// Per robot a_if^ - a_if with a_if = mu_f m g e_v / N (equal shares, world frame).
std::vector<Eigen::Vector2d> coulomb_errors(const Simulation& sim);

/// A force the video draws as a 35 px arrow: a robot's share of the floor's resistance [N].
double typical_robot_force(const Scenario& scenario);

/// The box of floor a run covers (payload corners and robots over the whole run),
/// found by simulating it once without outputs: deterministic, so it is exact.
/// Returns the time the run ends (earlier than the duration at a goal).
double run_bounds(const Scenario& scenario, Eigen::Vector2d& lo, Eigen::Vector2d& hi);

/// Collects the samples and snapshots of the paper-style figures during a run.
class FigureRecorder {
 public:
  /// samples: about how many time samples; snapshots: how many payload snapshots.
  FigureRecorder(const Scenario& scenario, int samples = 1500, int snapshots = 8);
  /// Call after every step (and once before the first).
  void observe(const Simulation& sim);
  const video::FigureData& data() const { return data_; }

 private:
  video::FigureData data_;
  long long sample_every_ = 1, total_steps_ = 1;
  int snapshots_ = 2, next_snapshot_ = 0;  // snapshot j at step round(j * total / (snapshots - 1))
};

}  // namespace carry::sandbox
