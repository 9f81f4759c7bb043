#pragma once
// A second integrator of the paper's model for the tests, written apart from World
// and Box2D: the payload and its robots as one rigid body in the plane, in double.
//
//   m v' = sum_i u_i + f_c - mu_v v                    eqs. (1)-(2), f_c Coulomb
//   J w' = sum_i r_i x u_i - mu_v (J/m) w              (no Coulomb moment: the paper's mode)
//   r_i  = R(theta) (a_i - c),  robot i's velocity v + w x r_i
//
// with m = m_o + N m_r, c the system's centre of mass in the payload frame, J about it
// (the payload's I_o, each robot a disc of its radius, parallel axes). The Coulomb
// force has the stiction rule of docs/model.md: over a step, the force that stops the
// system if that takes no more than mu_f m g, else mu_f m g against the velocity the
// step would otherwise produce. It steps as Box2D does (semi-implicit Euler, damping
// as division by 1 + h c), so that the two agree step for step up to rounding, and it
// drives the same agents/ controllers through the same Measurement.
//
// Beyond the paper, written out here again rather than shared with sandbox/: robots of
// different masses; failures that stop a robot or fix its force (not detach); a cap on
// |u_i|; v_des(t), with sigma_x against its running sum; and friction patches, with the
// weight on support points (the payload's mass over the cells of the floor's
// support_grid, each robot's at its attachment point) and the Coulomb force at their
// mu-weighted centroid, the rule of docs/model.md; and each robot's velocity reading
// scaled by its own factor (velocity_sensor.scale_error, drawn here again from the robot's
// stream). No velocity noise (its draws are World's own).

#include <Eigen/Core>
#include <vector>

#include "agents/transport_agent.h"
#include "sandbox/model/scenario.h"

namespace carry::test {

class ReducedModel {
 public:
  /// Obstacle-free scenarios in the paper's mode (no Coulomb moment arm), without
  /// detaching robots or velocity-sensor errors.
  explicit ReducedModel(const sandbox::Scenario& scenario);

  /// A control tick when one is due, then one physics step of dt.
  void step();
  bool finished() const { return steps_ >= total_steps_; }

  double time() const { return steps_ * h_; }
  const Eigen::Vector2d& com() const { return x_; }
  const Eigen::Vector2d& velocity() const { return v_; }
  double angle() const { return theta_; }
  double angular_velocity() const { return w_; }
  /// sigma of eq. (6) in the task frame (along the heading, to its left) [m].
  Eigen::Vector2d sigma() const;

 private:
  Eigen::Vector2d robot_velocity(int i) const;
  Eigen::Vector2d arm(int i) const;  // r_i in the world frame
  void patch_friction(double& limit, Eigen::Vector2d& centroid, Eigen::Vector2d& viscous, double& moment) const;

  sandbox::Scenario scenario_;
  std::vector<Eigen::Vector2d> support_;  // support points, payload frame minus c
  std::vector<double> support_mass_;
  double distance_ = 0.0;  // sum of v_des(t) h: the task's distance by now [m]

  std::vector<agents::TransportAgent> agents_;
  std::vector<Eigen::Vector2d> local_arms_;  // a_i - c
  std::vector<Eigen::Vector2d> forces_;
  std::vector<double> scales_;  // 1 + s_i: robot i's velocity reading over the truth
  Eigen::Vector2d x_, x0_, v_, heading_;
  double theta_ = 0.0, w_ = 0.0;
  double m_ = 0.0, J_ = 0.0, c_ = 0.0, limit_ = 0.0, h_ = 0.0, v_des_ = 0.0;
  long long steps_ = 0, total_steps_ = 0;
  int control_every_ = 1, until_tick_ = 0;
};

}  // namespace carry::test
