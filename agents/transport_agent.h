#pragma once
// One robot's decentralized agent: the transport task (the heading, or planned goal
// lines followed from its own odometry), a control law (control_law.h; the paper's
// eq. (3) with eqs. (17)-(22) by default, composite_law.h) and, when avoidance is on,
// a local avoidance law fed by its own range readings (avoidance_law.h):
//
//   u_i = law(own Measurement, tracked velocity) + avoidance force(own ranges)
//
// where the tracked velocity is v_des d of the current goal line, or what a steering
// avoidance law (gap_law.h) makes of it.
//
// Goal lines (TransportTask::route): the robot integrates its own velocity
// (odometry) and turns onto line k+1 once its progress along line k reaches the
// line's length; the next line starts at the planned corner, so errors do not
// accumulate. It never sees the payload's position. Past the last line v_des = 0.
//
// Ports: input Measurement (own velocity, own last force, dt, own range readings);
// output the force u_i. No payload state, team size, teammates or friction values.
// With Windup::Freeze the law's integrators are held over an interval that starts with
// an obstacle near (the avoidance law says when).

#include <Eigen/Core>
#include <memory>
#include <optional>

#include "agents/avoidance_law.h"
#include "agents/control_law.h"
#include "agents/controller_config.h"
#include "agents/measurement.h"
#include "agents/safety_filter.h"
#include "agents/team_silhouette.h"

namespace carry::agents {

class TransportAgent {
 public:
  /// Throws std::invalid_argument naming the offending value.
  explicit TransportAgent(const AgentConfig& config, const Grasp& grasp = {});
  TransportAgent(const TransportAgent& other);
  TransportAgent& operator=(const TransportAgent& other);
  TransportAgent(TransportAgent&&) noexcept = default;
  TransportAgent& operator=(TransportAgent&&) noexcept = default;
  ~TransportAgent();

  /// New gains, task or avoidance (the interactive window's sliders); the state
  /// (integral, estimates, filters, odometry, goal line, the avoidance law's side) carries
  /// on, unless a law's name changes, which starts that law anew.
  void set_config(const AgentConfig& config);

  /// One control tick: integrates the state over m.dt and returns u_i [N].
  Eigen::Vector2d act(const Measurement& m);

  /// The goal line being followed (route.size() once past the last).
  std::size_t segment() const { return segment_; }
  /// Own odometry: the integral of own velocity since the start [m].
  const Eigen::Vector2d& odometry() const { return odometry_; }
  /// Own signed distance to the left of the current goal line, from odometry [m].
  double line_offset() const;
  /// The same for a displacement from the start other than own odometry [m].
  double line_offset(const Eigen::Vector2d& displacement) const;

  const ControlLaw& law() const { return *law_; }
  /// The law's Theta_i^ = [m_i^ kg, a_ifx^ N, a_ify^ N, a_iv^ N s/m] (zeros for laws without).
  Eigen::Vector4d estimates() const { return law_->estimates(); }
  /// The avoidance force included in the last force [N].
  const Eigen::Vector2d& repulsion() const { return repulsion_; }
  /// The velocity the control law tracked at the last tick: v_des d, or the avoidance law's [m/s].
  const Eigen::Vector2d& tracked_velocity() const { return tracked_velocity_; }
  /// The avoidance law's mode at the last tick (0 = nothing that matters sensed) and its name ("off" without).
  int avoidance_mode() const { return mode_; }
  const char* avoidance_mode_name() const;
  /// Whether the law's integrators are held (Windup::Freeze with an obstacle near).
  bool frozen() const { return frozen_; }
  /// dTheta_i^/dt at the last tick.
  Eigen::Vector4d estimate_rate() const { return law_->estimate_rate(); }
  /// int_0^t s_i dt [m].
  Eigen::Vector2d error_integral() const { return law_->error_integral(); }
  /// e_i of eq. (20) at the last tick [W]; 0 for laws that do not adapt.
  double prediction_error() const { return law_->prediction_error(); }
  const AgentConfig& config() const { return config_; }
  const Grasp& grasp() const { return grasp_; }

 private:
  friend class AgentBatch;  // steps plain agents as one batch and hands their state back

  void follow_route();  // switch goal lines from own odometry
  void set_avoidance();
  void set_safety();  // safety_ from config_.avoidance.safety
  void turn_with_steering(const Eigen::Vector2d& tracked);
  /// The scan of `m` without the robot's own team's hits (team_silhouette.h); `turn`: the
  /// payload's turn [rad] by its compass.
  const std::vector<RangeReading>& own_readings(const Measurement& m, double turn);

  AgentConfig config_;
  Grasp grasp_;  // kept by set_config: it is the robot's, not the team's
  std::unique_ptr<ControlLaw> law_;
  std::unique_ptr<AvoidanceLaw> avoidance_;  // null when avoidance is off
  std::optional<SafetyGains> safety_;        // avoidance.safety, when enabled (and avoidance is on)
  Eigen::Vector2d direction_;        // d of the current goal line (zero past the last)
  double speed_ = 0.0;               // v_des(t) at the last tick [m/s]
  Eigen::Vector2d target_velocity_;  // v_des(t) d of the current goal line
  std::size_t segment_ = 0;
  Eigen::Vector2d segment_start_ = Eigen::Vector2d::Zero();  // where the current line starts, in odometry
  Eigen::Vector2d odometry_ = Eigen::Vector2d::Zero();
  Eigen::Vector2d v_prev_ = Eigen::Vector2d::Zero();
  Eigen::Vector2d repulsion_ = Eigen::Vector2d::Zero();
  Eigen::Vector2d tracked_velocity_ = Eigen::Vector2d::Zero();
  int mode_ = 0;
  double steer_ = 0.0;  // the tracked heading's angle from the task's, last tick [rad]
  bool frozen_ = false;  // decided at a tick, applies to the integration over the next interval
  bool started_ = false;
  double heading_start_ = 0.0;  // own compass at the first avoidance tick
  bool heading_known_ = false;
  TeamSilhouette silhouette_;               // which rays meet the team, learnt from the first scans
  unsigned long long learnt_scan_ = 0;      // the last scan it learnt from
  unsigned long long filtered_scan_ = 0;    // the scan *filtered_ holds (0: none)
  const std::vector<RangeReading>* filtered_ = nullptr;  // into silhouette_; not copied with the agent
  Eigen::Vector2d breach_integral_ = Eigen::Vector2d::Zero();  // of the safety brake's velocity over a breach [m]
};

}  // namespace carry::agents
