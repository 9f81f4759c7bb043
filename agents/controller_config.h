#pragma once
// Configuration of one robot's controller: gains and the transport task.
// Defaults are the paper's Section V values.

#include <Eigen/Core>
#include <string>
#include <vector>

#include "agents/speed_profile.h"

namespace carry::agents {

/// Which adaptation law drives the estimates Theta_i of the composite law (composite_law.h).
enum class Adaptation {
  None,             ///< PI controller of the prior paper: eq. (3), estimates frozen at theta0
  TrackingError,    ///< TEB only: eq. (21) without the prediction-error term
  PredictionError,  ///< PEB only: eq. (21) without the tracking-error term
  Composite,        ///< the paper's composite law, eq. (21)
};

/// Scenario-file name of each law: "pi", "teb", "peb", "composite".
std::string adaptation_name(Adaptation a);

struct ControllerGains {
  /// The control law by its registered name (control_law.h): "composite" (the paper's
  /// law), "teb", "peb", "pi", or a law registered by the user.
  std::string law = "composite";
  double k = 0.2;     ///< proportional gain K = k I [N s/m], > 0
  double k_i = 0.01;  ///< integral gain K_I = k_I I [N/m], >= 0
  /// Adaptation gains, Gamma = diag(gamma) for [m, a_fx, a_fy, a_v]; each > 0.
  Eigen::Vector4d gamma = Eigen::Vector4d::Constant(0.6);
  double lambda = 1.0;  ///< pole of the 1/(s + lambda) regressor filter [1/s], > 0
  /// Initial estimates Theta_i(0) = [m_i kg, a_ifx N, a_ify N, a_iv N s/m].
  Eigen::Vector4d theta0 = Eigen::Vector4d::Zero();
};

/// What the integral and adaptive terms do while the repulsive term acts.
enum class Windup {
  None,    ///< keep integrating s_i and adapting: they wind up while the team is pushed off its line
  Freeze,  ///< hold int s_i and Theta_i^ while any obstacle is within the influence distance
};

/// The local obstacle avoidance added to eq. (3) (the paper's future work, Fig. 9).
/// "firas": Khatib's FIRAS potential of the sensed points, averaged over the ray ring;
/// "vortex": FIRAS plus a tangential part that turns every robot to the same side;
/// "gap": steers the tracked velocity onto the nearest heading whose corridor is free.
struct AvoidanceGains {
  bool enabled = false;
  std::string law = "firas";  ///< the avoidance law by its registered name (avoidance_law.h)
  double gain = 0.02;        ///< firas, vortex: eta [N m^2], > 0
  double influence = 0.8;    ///< firas, vortex: rho_0, no force from points farther than this [m], > 0
  double max_force = 0.0;    ///< firas, vortex: cap on |u_rep| [N]; 0 for none
  double tangential = 1.0;   ///< vortex: tangential over radial magnitude, >= 0
  double clearance = 0.15;   ///< gap: margin kept around the team's footprint [m], > 0
  double lookahead = 3.0;    ///< gap: free length a heading needs ahead [m], > 0
  double max_turn_deg = 80.0;  ///< gap: the farthest heading from the task's [deg], in (0, 90)
  double return_gain = 0.05;   ///< vortex, gap: back to the goal line when clear [1/s], >= 0
  /// gap: from each robot's own compass, turn the team back to its starting angle at this
  /// rate [1/s], place the footprint at the angle it has, and take the goal-line offset of
  /// the payload's centre rather than of the robot; >= 0, 0: off (the fixed-angle law).
  double heading_hold = 0.0;
  Windup windup = Windup::None;
};

/// One goal line of a planned route: head along `heading` for `length` metres.
struct GoalLine {
  Eigen::Vector2d heading = Eigen::Vector2d::UnitX();  ///< unit, world frame
  double length = 0.0;                                 ///< [m], > 0
};

/// What the robot's state does when it turns onto the next goal line.
enum class CornerIntegral {
  Carry,   ///< keep int s_i and Theta_i^ as they are: the paper's law, untouched
  Reset,   ///< start int s_i afresh on each goal line
  Rotate,  ///< turn int s_i and the Coulomb estimate a_if^ by the corner's angle: the
           ///< resistance follows the motion (eq. 1), so does its estimate
};

struct TransportTask {
  double v_des = 0.1;                                   ///< target speed [m/s], > 0 (a profile's mean)
  SpeedProfile profile;  ///< v_des(t) from the robot's own clock; constant v_des by default
  Eigen::Vector2d heading = Eigen::Vector2d::UnitX();   ///< unit target direction d (world frame)
  /// Goal lines to follow in order instead of the one heading; the robot stops
  /// (v_des -> 0) at the end of the last. Empty: the straight-heading task.
  std::vector<GoalLine> route;
  CornerIntegral corner = CornerIntegral::Carry;
};

/// What a robot knows of the payload it holds, fixed at the start: its grasp point and
/// the payload's footprint, never the payload's state (position, angle, velocity) after.
/// Avoidance laws that reason about the team's footprint (gap) use it.
struct Grasp {
  bool known = false;
  Eigen::Vector2d offset = Eigen::Vector2d::Zero();        ///< own position minus the payload's centre at the start, world frame [m]
  Eigen::Vector2d half_extents = Eigen::Vector2d::Zero();  ///< the footprint's half size, payload frame [m]
  double angle = 0.0;                                      ///< the payload's angle at the start [rad]
};

struct AgentConfig {
  ControllerGains gains;
  TransportTask task;
  AvoidanceGains avoidance;
};

}  // namespace carry::agents
