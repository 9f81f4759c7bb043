#pragma once
// A safety filter on a robot's commanded velocity from its own range readings: a control
// barrier function per ray (`avoidance.safety` in a scenario file wraps any avoidance law
// in it). Each hit j, at distance d_j along the unit direction u_j, gives the
// barrier h_j = d_j - margin; a static obstacle point closes at the rate u_j . v, so
//   dh_j/dt = -u_j . v >= -rate h_j   <=>   u_j . v <= rate (d_j - margin).
// The scan is `age` seconds old: the robot may have come up to speed * age nearer since,
// so d_j is taken as d_j - speed * age. The filter returns the velocity nearest to the
// wanted one that meets every constraint (a quadratic programme in the plane, solved
// exactly over its active sets), or zero when none does.
//
// What it guarantees, and when: for a robot whose velocity is the filtered command, among
// static obstacles, with readings that are exact and no older than `age`, each ray's
// clearance h_j(t) >= h_j(0) e^{-rate t}: it never falls below the margin along the rays. It
// says nothing of points between two rays (a ring of R rays at distance d misses up to
// d (1 - cos(pi / R)) of an obstacle's nearer side), of a velocity that lags the command (a
// welded team's robot follows the team), nor of noise beyond the margin.

#include <Eigen/Core>
#include <string>
#include <vector>

#include "agents/controller_config.h"
#include "agents/measurement.h"
#include "agents/parameters.h"

namespace carry::agents {

struct SafetyGains {
  double margin = 0.1;  ///< clearance kept along each ray [m], >= 0
  double rate = 1.0;    ///< how fast the barrier may close, alpha [1/s], > 0
  /// Force per m/s by which the robot's own velocity breaks the barriers [N s/m], >= 0; 0:
  /// only the tracked velocity is filtered.
  double brake = 0.0;
  /// Force per metre of the brake's integral over a breach [N/m], >= 0: while the own velocity
  /// keeps breaking a barrier the brake grows with the integral of the breach (reset once
  /// none is broken), so that a push the robot cannot see, its teammates', is held. 0: none.
  double brake_integral = 0.0;
  /// A cap on the own speed as one more barrier of the brake, in multiples of the task's v_des
  /// [-], >= 0: the part of the own velocity beyond it is braked like a breach (a team that
  /// bursts free after a stand is slowed before it meets what it cannot stop for). 0: none.
  double speed_limit = 0.0;
};

/// The keys of `avoidance.safety`: enabled, margin, rate, brake, brake_integral, speed_limit.
const ParamTable& safety_filter_table();
/// `given` over the table's defaults, checked: throws std::invalid_argument
/// "avoidance.safety: <key> must be ..." for an unknown key or a bad value.
Params safety_params(const Params& given);
/// Why a block of every key, each checked, contradicts itself (speed_limit without a brake), or "".
std::string safety_conflict(const Params& p);
/// The gains of a block of safety_filter_table()'s keys (every key present, checked).
SafetyGains safety_gains(const Params& p);

/// The constraint of one hit: u . v <= bound.
struct VelocityConstraint {
  Eigen::Vector2d u = Eigen::Vector2d::UnitX();
  double bound = 0.0;  ///< [m/s]
};

/// The constraints of the readings' hits that can bind a velocity within |wanted| of
/// `wanted` (farther ones cannot); `speed` bounds the robot's speed since the scan [m/s].
std::vector<VelocityConstraint> safety_constraints(const std::vector<RangeReading>& readings,
                                                   const Eigen::Vector2d& wanted, double age, double speed,
                                                   const SafetyGains& g);

/// The constraints of the hits on the team's footprint moving as one body at velocity v
/// without turning: hit j's clearance from the footprint (the grasp's box, turned by `turn`
/// [rad]), h_j, closes at n_j . v, n_j the unit normal from the box's nearest point; so
///   n_j . v <= rate (h_j - speed * age - margin).
/// A hit within the box on a ray whose entry of `team_distance` is >= 0 (it meets the team:
/// TeamSilhouette::team_distance) is the team's range noise, skipped; any other (an obstacle
/// that a rough grasp draws inside) bounds the velocity along its ray u_j:
///   u_j . v <= rate (-depth_j - speed * age - margin), depth_j below the box's nearest face.
/// Without a known grasp, safety_constraints() of the robot's own point.
std::vector<VelocityConstraint> footprint_constraints(const std::vector<RangeReading>& readings, const Grasp& grasp,
                                                      double turn, const Eigen::Vector2d& wanted, double age,
                                                      double speed, const SafetyGains& g,
                                                      const std::vector<double>& team_distance = {});

/// footprint_constraints() before it drops the constraints that cannot bind: for filtering
/// more than one velocity against one scan, each with binding_constraints() of a copy.
std::vector<VelocityConstraint> all_footprint_constraints(const std::vector<RangeReading>& readings,
                                                          const Grasp& grasp, double turn, double age, double speed,
                                                          const SafetyGains& g,
                                                          const std::vector<double>& team_distance = {});

/// Of `all`, the constraints that can bind a velocity within |wanted| of `wanted` (every one
/// when a bound is negative: zero is then not safe).
std::vector<VelocityConstraint> binding_constraints(std::vector<VelocityConstraint> all, const Eigen::Vector2d& wanted);

/// The velocity nearest to `wanted` meeting every constraint; zero if none does.
Eigen::Vector2d nearest_safe_velocity(const std::vector<VelocityConstraint>& constraints,
                                      const Eigen::Vector2d& wanted);

/// Both steps: the filtered command.
Eigen::Vector2d safe_velocity(const std::vector<RangeReading>& readings, const Eigen::Vector2d& wanted, double age,
                              double speed, const SafetyGains& g);

}  // namespace carry::agents
