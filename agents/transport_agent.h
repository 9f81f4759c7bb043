#pragma once
// One robot's decentralized controller: the paper's control law eq. (3) with
// the composite adaptation law eqs. (17)-(22), or one of its ablations.
//
//   s_i   = x_i' - v_des d                                   (velocity error)
//   u_i   = -k s_i - k_I int_0^t s_i + a_if^ + a_iv^ x_i'     eq. (3)
//           + u_rep(own range readings)                      (repulsive_term.h)
//   e_i   = w_i Theta_i^ - zeta_i                              eq. (20)
//   Theta_i^' = -Gamma (Y_i^T s_i + w_i^T e_i)                 eq. (21)
//   Y_i   = [0_{2x1}  I  x_i']                                 eq. (22)
//
// Sign convention: a_if is the Coulomb resistance the robot must overcome, so
// it points ALONG the motion and enters eq. (3) with a plus sign; eqs. (15)-(16)
// need this sign. (Eq. (4) writes a_if = eps_if f_f with f_f opposing the
// motion; we use a_if = -eps_if f_f.) The same holds for a_iv >= 0.
//
// Goal lines (TransportTask::route): the robot integrates its own velocity
// (odometry) and turns onto line k+1 once its progress along line k reaches the
// line's length; the next line starts at the planned corner, so errors do not
// accumulate. It never sees the payload's position. Past the last line v_des = 0.
//
// Ports: input Measurement (own velocity, own last force, dt, own range
// readings); output the force u_i. No payload state, team size, teammates or
// friction values. With Windup::Freeze the integral and Theta_i^ are held over
// an interval that starts with an obstacle within rho_0; the regressor filters
// keep running (they only filter measured signals).

#include <Eigen/Core>

#include "agents/controller_config.h"
#include "agents/measurement.h"
#include "agents/power_regressor.h"

namespace carry::agents {

class TransportAgent {
 public:
  /// Throws std::invalid_argument naming the offending value.
  explicit TransportAgent(const AgentConfig& config);

  /// New gains, task or avoidance (the interactive window's sliders); the state
  /// (integral, estimates, filters, odometry, goal line) carries on.
  void set_config(const AgentConfig& config);

  /// One control tick: integrates the state over m.dt and returns u_i [N].
  Eigen::Vector2d act(const Measurement& m);

  /// The goal line being followed (route.size() once past the last).
  std::size_t segment() const { return segment_; }
  /// Own odometry: the integral of own velocity since the start [m] (kept with goal lines only).
  const Eigen::Vector2d& odometry() const { return odometry_; }

  /// Theta_i^ = [m_i^ kg, a_ifx^ N, a_ify^ N, a_iv^ N s/m].
  const Eigen::Vector4d& estimates() const { return theta_; }
  /// The repulsive term included in the last force [N].
  const Eigen::Vector2d& repulsion() const { return repulsion_; }
  /// Whether the integral and the estimates are held (Windup::Freeze with an obstacle near).
  bool frozen() const { return frozen_; }
  /// dTheta_i^/dt of eq. (21) at the last tick.
  const Eigen::Vector4d& estimate_rate() const { return theta_rate_; }
  /// int_0^t s_i dt [m].
  const Eigen::Vector2d& error_integral() const { return integral_; }
  /// e_i of eq. (20) at the last tick [W]; stays 0 for the PI law, which does not adapt.
  double prediction_error() const { return prediction_error_; }
  const AgentConfig& config() const { return config_; }

 private:
  void follow_route();  // switch goal lines from own odometry

  AgentConfig config_;
  Eigen::Vector2d target_velocity_;  // v_des d of the current goal line
  std::size_t segment_ = 0;
  Eigen::Vector2d segment_start_ = Eigen::Vector2d::Zero();  // where the current line starts, in odometry
  Eigen::Vector2d odometry_ = Eigen::Vector2d::Zero();
  Eigen::Vector2d v_prev_ = Eigen::Vector2d::Zero();
  PowerRegressor regressor_;
  Eigen::Vector4d theta_;
  Eigen::Vector4d theta_rate_ = Eigen::Vector4d::Zero();
  Eigen::Vector2d integral_ = Eigen::Vector2d::Zero();
  Eigen::Vector2d s_prev_ = Eigen::Vector2d::Zero();
  double prediction_error_ = 0.0;
  Eigen::Vector2d repulsion_ = Eigen::Vector2d::Zero();
  bool frozen_ = false;  // decided at a tick, applies to the integration over the next interval
  bool started_ = false;
  bool tracking_term_ = false, prediction_term_ = false, adapts_ = false;  // from the Adaptation
};

}  // namespace carry::agents
