#pragma once
// Configuration of one robot's controller: gains and the transport task.
// Defaults are the paper's Section V values.

#include <Eigen/Core>
#include <map>
#include <string>
#include <vector>

#include "agents/parameters.h"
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

/// The control law and its parameters. The keys are the law's own (its ParamTable,
/// control_law.h); keys not given take the law's defaults when it is made.
struct ControllerGains {
  /// The control law by its registered name (control_law.h): "composite" (the paper's
  /// law), "teb", "peb", "pi", or a law registered by the user.
  std::string law = "composite";
  Params params;  ///< composite: k, k_i, gamma, lambda, theta0 (composite_law.h)
};

/// What the integral and adaptive terms do while the repulsive term acts.
enum class Windup {
  None,    ///< keep integrating s_i and adapting: they wind up while the team is pushed off its line
  Freeze,  ///< hold int s_i and Theta_i^ while any obstacle is within the influence distance
};

/// The local obstacle avoidance added to eq. (3) (the paper's future work, Fig. 9): which
/// law, and each law's parameters by its name (a scenario file's `avoidance.<law>` blocks, so
/// that a sweep over the law keeps each one's values). Keys not given take the law's defaults.
struct AvoidanceGains {
  bool enabled = false;
  std::string law = "firas";  ///< the avoidance law by its registered name (avoidance_law.h)
  std::map<std::string, Params> laws;  ///< parameters by law name; the chosen law's is `laws[law]`
  Windup windup = Windup::None;
  /// The safety filter's block (safety_filter.h: enabled, margin, rate, brake); keys not given take
  /// its defaults (off).
  Params safety;
  /// Relative error of the grasp a robot assumes (its arm, the payload's size), the spread of
  /// a normal draw per robot and quantity; 0: each robot knows its grasp.
  double grasp_error = 0.0;
  /// The robot's scan sees its own team (sensing.occlusion): the hits at the distances its
  /// first scans met the team are dropped (team_silhouette.h).
  bool self_filter = false;
  /// How much nearer than the learnt distance a hit may end and still be the team [m]: the
  /// welds' give and five times the ring's range noise (the sensor's specification).
  double self_tolerance = 0.03;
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
