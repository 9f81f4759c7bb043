#include "sandbox/recording/summary_json.h"

#include <cmath>

namespace carry::sandbox {

namespace {

Json optional(const std::optional<double>& x) { return x ? Json(*x) : Json(nullptr); }
Json pair(const Eigen::Vector2d& v) { return Json::array({v.x(), v.y()}); }

}  // namespace

Json to_json(const Summary& s) {
  Json j;
  j["program"] = s.program;
  j["version"] = s.version;
  j["scenario"] = s.scenario;
  j["overrides"] = s.overrides;
  j["seed"] = s.seed;
  j["controller"] = s.controller;
  j["robots"] = s.robots;
  j["simulated_time"] = s.simulated_time;
  j["steps"] = s.steps;
  j["dt"] = s.dt;
  j["completed"] = s.completed;
  j["interrupted"] = s.interrupted;
  j["diverged"] = s.diverged;
  j["welds_failed"] = s.welds_failed;
  j["final_drift"] = s.final_drift;
  j["max_drift"] = s.max_drift;
  j["final_sigma_x"] = s.final_sigma_x;
  j["total_rotation"] = s.total_rotation;
  j["total_rotation_deg"] = s.total_rotation * 180.0 / M_PI;
  j["max_rotation"] = s.max_rotation;
  j["final_speed"] = s.final_speed;
  j["final_speed_error"] = s.final_speed_error;
  j["final_speed_error_fraction"] = s.final_speed_error_fraction;
  j["final_velocity_error"] = s.final_velocity_error;
  j["final_angular_velocity"] = s.final_angular_velocity;
  j["time_within_5pct"] = optional(s.time_within_5pct);
  j["final_v_des"] = s.final_v_des;
  j["stalled"] = s.stalled;
  j["stalled_since"] = optional(s.stalled_since);
  j["failed_robots"] = s.failed_robots;
  j["saturated_fraction"] = s.saturated_fraction;
  const auto& e = s.estimates;
  Json est;
  est["coulomb_sum"] = pair(e.coulomb_sum);
  est["coulomb_sum_norm"] = e.coulomb_sum.norm();
  est["coulomb_sum_along_heading"] = e.coulomb_sum_along_heading;
  est["coulomb_true"] = e.coulomb_true;
  est["coulomb_ratio"] = e.coulomb_true > 0 ? e.coulomb_sum.norm() / e.coulomb_true : NAN;
  est["viscous_sum"] = e.viscous_sum;
  est["viscous_true"] = e.viscous_true;
  j["estimates"] = est;
  j["path_length"] = s.path_length;
  const auto& o = s.obstacles;
  j["obstacles"] = {{"count", o.count},
                    {"contacts", o.contacts},
                    {"contact_impulse", o.contact_impulse},
                    {"min_clearance", optional(o.min_clearance)},
                    {"avoidance", o.avoidance},
                    {"windup", o.windup}};
  if (s.route) {
    const auto& r = *s.route;
    j["route"] = {{"goal_lines", r.goal_lines},
                  {"max_deviation", r.max_deviation},
                  {"deviation_bound", r.deviation_bound},
                  {"within_bound", r.max_deviation < r.deviation_bound},
                  {"final_deviation", r.final_deviation},
                  {"corner", r.corner},
                  {"segments_done_min", r.segments_done_min},
                  {"segments_done_max", r.segments_done_max}};
  }
  if (s.goal) {
    const auto& g = *s.goal;
    j["goal"] = {{"position", pair(g.position)},
                 {"tolerance", g.tolerance},
                 {"reached", g.time.has_value()},
                 {"time", optional(g.time)}};
  }
  j["max_attachment_error"] = s.max_attachment_error;
  const auto& p = s.prediction;
  j["prediction"] = {{"theta_ss_deg", p.theta_ss * 180.0 / M_PI},
                     {"error_norm", p.error_norm},
                     {"simulated_theta_deg", s.total_rotation * 180.0 / M_PI},
                     {"simulated_error_norm", p.simulated_error_norm},
                     {"rho", p.rho},
                     {"b", p.b},
                     {"beta_deg", p.beta * 180.0 / M_PI},
                     {"D", p.D},
                     {"arm_sum", p.arm_sum},
                     {"steady_theta_ss_deg", p.steady_theta_ss * 180.0 / M_PI},
                     {"steady_error_norm", p.steady_error_norm},
                     {"own_steady_theta_deg", p.own_steady_theta * 180.0 / M_PI}};
  j["wall_seconds"] = s.wall_seconds;
  j["realtime_factor"] = s.wall_seconds > 0 ? s.simulated_time / s.wall_seconds : NAN;
  return j;
}

}  // namespace carry::sandbox
