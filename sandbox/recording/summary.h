#pragma once
// The run's metrics as a plain struct (what summary.json holds, summary_json.h),
// and the observer that measures them at every physics step.

#include <Eigen/Core>
#include <cmath>
#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include "sandbox/simulation/step_observer.h"

namespace carry::sandbox {

struct Summary {
  std::string program = "carry", version, scenario;  ///< version of carry; the scenario file
  std::vector<std::string> overrides;                ///< the --set key=value applied
  std::uint64_t seed = 0;
  std::string controller;                            ///< the control law's name
  int robots = 0;
  double simulated_time = 0.0, dt = 0.0;             ///< [s]
  long long steps = 0;
  bool completed = false, interrupted = false, diverged = false, welds_failed = false;
  double final_drift = 0.0, max_drift = 0.0;         ///< sigma_y at the end, max |sigma_y| [m]
  double final_sigma_x = 0.0;                        ///< [m]
  double total_rotation = 0.0, max_rotation = 0.0;   ///< theta - theta(0) at the end, its max |.| [rad]
  double final_speed = 0.0;                          ///< [m/s]
  double final_speed_error = 0.0;                    ///< | |v| - v_des | [m/s]
  double final_speed_error_fraction = 0.0;           ///< the same over v_des
  double final_velocity_error = 0.0;                 ///< |v - v_des d| [m/s]
  double final_angular_velocity = 0.0;               ///< [rad/s]
  std::optional<double> time_within_5pct;            ///< from when |v| stays within 5 % of v_des(t) [s]
  double final_v_des = 0.0;                          ///< v_des(t) at the end [m/s]
  /// Stalled: the speed stayed under 10 % of v_des(t) over the run's last 10 s (or all of a
  /// shorter run); since when [s].
  bool stalled = false;
  std::optional<double> stalled_since;
  int failed_robots = 0;                             ///< failures that happened (robots.failures)
  double saturated_fraction = 0.0;                   ///< control ticks with |u_i| capped, over all robots' ticks
  struct Estimates {
    Eigen::Vector2d coulomb_sum = Eigen::Vector2d::Zero();  ///< sum_i a_if^ [N]
    double coulomb_sum_along_heading = 0.0, coulomb_true = 0.0;  ///< [N]; mu_f m g
    double viscous_sum = 0.0, viscous_true = 0.0;          ///< sum_i a_iv^; mu_v [N s/m]
  } estimates;
  double path_length = 0.0;                          ///< [m]
  struct Obstacles {
    int count = 0;
    long long contacts = 0;
    double contact_impulse = 0.0;                    ///< [N s]
    std::optional<double> min_clearance;             ///< [m]
    bool avoidance = false;
    std::string windup;
  } obstacles;
  struct Route {
    int goal_lines = 0;
    double max_deviation = 0.0, deviation_bound = 0.0, final_deviation = 0.0;  ///< [m]
    std::string corner;
    long long segments_done_min = 0, segments_done_max = 0;
  };
  std::optional<Route> route;                        ///< with planned goal lines
  struct Goal {
    Eigen::Vector2d position = Eigen::Vector2d::Zero();
    double tolerance = 0.0;
    std::optional<double> time;                      ///< when reached [s]
  };
  std::optional<Goal> goal;                          ///< when the task has a goal
  double max_attachment_error = 0.0;                 ///< [m]
  /// The paper's steady-state prediction from the initial placement (eqs. (29)-(31),
  /// model/rotation_prediction.h), beside what the run gives.
  struct Prediction {
    double theta_ss = 0.0;              ///< eq. (29)'s stable root [rad]; NaN if degenerate
    double error_norm = 0.0;            ///< eq. (31) [m]
    double simulated_error_norm = 0.0;  ///< |sigma| at the end of the run [m]
    double rho = 0.0, b = 0.0, beta = 0.0, D = 0.0, arm_sum = 0.0;
    /// The steady state with equal shares from eqs. (1)-(3) directly (steady_rotation_equal_shares,
    /// rotation_prediction.h), which the runs reach: its rotation [rad] and |sigma| [m]; NaN
    /// for a law without k_i.
    double steady_theta_ss = 0.0, steady_error_norm = 0.0;
    /// The same balance with each robot's estimates where the run ends (a_if^ + a_iv^ v_des d):
    /// where a run whose estimates have settled sits [rad].
    double own_steady_theta = 0.0;
  };
  Prediction prediction;
  double wall_seconds = 0.0;
};

class SummaryRecorder : public StepObserver {
 public:
  void step(const Simulation& sim) override;
  /// Folds in the last state, also one that broke down (the loop's observers never see it).
  void end(const Simulation& sim, const RunInfo& info) override;
  /// All metrics, computed from the state now and what was observed.
  Summary summary(const Simulation& sim, const RunInfo& info) const;

  double max_attachment_error() const { return max_attachment_error_; }
  /// The earliest time from which |‖v‖ - v_des(t)| stayed within 5 % of v_des(t); < 0 if never.
  double settle_time(const Simulation& sim) const;

 private:
  double max_drift_ = 0.0;             // max |sigma_y| [m]
  double path_length_ = 0.0;           // distance travelled by the centre of mass [m]
  Eigen::Vector2d last_com_ = Eigen::Vector2d::Constant(NAN);
  double min_clearance_ = INFINITY;    // payload and robots to any obstacle [m]
  double max_route_deviation_ = 0.0;   // centre of mass from the planned polyline [m]
  double max_rotation_ = 0.0;          // max |theta - theta(0)| [rad]
  double max_attachment_error_ = 0.0;  // [m]
  double last_outside_ = 0.0;          // last time the speed was outside the 5 % band [s]
  bool ever_outside_ = false;
  bool outside_now_ = true;
  double last_moving_ = -1.0;          // last time the speed was >= 10 % of v_des(t) [s]
};

}  // namespace carry::sandbox
