#include "sandbox/recording/summary.h"

#include <algorithm>
#include <cmath>

#include "sandbox/model/names.h"
#include "sandbox/model/polyline.h"
#include "sandbox/model/rotation_prediction.h"
#include "sandbox/model/version.h"
#include "sandbox/simulation/world.h"

namespace carry::sandbox {

namespace {
constexpr double kSettleBand = 0.05;  // the 5 % band of v_des
}

void SummaryRecorder::end(const Simulation& sim, const RunInfo&) {
  max_attachment_error_ = std::max(max_attachment_error_, sim.world().max_attachment_error());
}

void SummaryRecorder::step(const Simulation& sim) {
  const World& w = sim.world();
  max_drift_ = std::max(max_drift_, std::abs(sim.lateral_drift()));  // sigma_y of eq. (6)
  max_rotation_ = std::max(max_rotation_, std::abs(w.payload_angle() - sim.initial_angle()));
  max_attachment_error_ = std::max(max_attachment_error_, w.max_attachment_error());
  const Eigen::Vector2d& c = w.com_position();
  if (std::isfinite(last_com_.x())) path_length_ += (c - last_com_).norm();
  last_com_ = c;
  if (!sim.scenario().task.route.empty())
    max_route_deviation_ = std::max(max_route_deviation_, distance_to_polyline(sim.scenario().task.route, c));
  if (w.obstacle_count() > 0) min_clearance_ = std::min(min_clearance_, w.clearance(std::min(2.0, min_clearance_)));
  const double vd = desired_speed(sim.scenario(), w.time());
  const double speed = w.com_velocity().norm();
  if (vd <= 0.0 || speed >= kStallSpeedFraction * vd) last_moving_ = w.time();
  outside_now_ = std::abs(speed - vd) > kSettleBand * std::max(vd, 1e-12);
  if (outside_now_) {
    last_outside_ = w.time();
    ever_outside_ = true;
  }
}

double SummaryRecorder::settle_time(const Simulation& sim) const {
  if (outside_now_) return -1.0;
  return ever_outside_ ? last_outside_ + sim.world().dt() : 0.0;
}

Summary SummaryRecorder::summary(const Simulation& sim, const RunInfo& info) const {
  const World& w = sim.world();
  const Scenario& sc = sim.scenario();
  const TrackingErrors e = sim.tracking();
  const double vd = desired_speed(sc, w.time());
  const Eigen::Vector2d v = w.com_velocity();
  Summary s;
  s.version = kVersion;
  s.scenario = sc.source;
  s.overrides = sc.overrides;
  s.seed = sc.simulation.seed;
  s.controller = sc.controller.gains.law;
  s.robots = w.robot_count();
  s.simulated_time = w.time();
  s.steps = sim.steps();
  s.dt = w.dt();
  s.completed = sim.finished() && !info.interrupted && !info.diverged && !info.welds_failed;
  s.interrupted = info.interrupted;
  s.diverged = info.diverged;
  s.welds_failed = info.welds_failed;
  s.final_drift = e.sigma.y();
  s.max_drift = max_drift_;
  s.final_sigma_x = e.sigma.x();
  s.total_rotation = w.payload_angle() - sim.initial_angle();
  s.max_rotation = max_rotation_;
  s.final_speed = v.norm();
  s.final_speed_error = std::abs(v.norm() - vd);
  s.final_speed_error_fraction = s.final_speed_error / nominal_speed(sc);
  s.final_v_des = vd;
  // A stall: not moving over the last kStallTime (all of a shorter run).
  const double still = w.time() - std::max(last_moving_, 0.0);
  if (sim.steps() > 0 && still >= std::min(kStallTime, w.time()) - 1e-9 && last_moving_ < w.time()) {
    s.stalled = true;
    s.stalled_since = std::max(last_moving_, 0.0);
  }
  s.failed_robots = sim.failed_robots();
  const double robot_ticks = static_cast<double>(sim.control_ticks()) * w.robot_count();
  s.saturated_fraction = robot_ticks > 0 ? static_cast<double>(sim.saturated_ticks()) / robot_ticks : 0.0;
  s.final_velocity_error = (v - vd * sim.heading()).norm();
  s.final_angular_velocity = w.payload_angular_velocity();
  if (const double settle = settle_time(sim); settle >= 0) s.time_within_5pct = settle;

  // Sum over robots of the Coulomb estimates a_if^ and viscous estimates a_iv^,
  // against the truth of eq. (1)/(4): sum a_if = mu_f m g e_v, sum a_iv = mu_v.
  for (const auto& a : sim.agents()) {
    s.estimates.coulomb_sum += a.estimates().segment<2>(1);
    s.estimates.viscous_sum += a.estimates()(3);
  }
  s.estimates.coulomb_sum_along_heading = s.estimates.coulomb_sum.dot(sim.heading());
  const FloorDef& floor = w.definition().floor;
  s.estimates.coulomb_true = w.coulomb_limit();  // mu_f m g; on patches, where the team is now
  s.estimates.viscous_true = floor.mu_v;
  s.path_length = path_length_;

  s.obstacles.count = w.obstacle_count();
  s.obstacles.contacts = w.contact_count();
  s.obstacles.contact_impulse = w.contact_impulse();
  if (w.obstacle_count() > 0 && std::isfinite(min_clearance_)) s.obstacles.min_clearance = min_clearance_;
  s.obstacles.avoidance = sc.avoidance.enabled;
  s.obstacles.windup = name_of(sc.avoidance.windup, windup_names());
  if (!sc.task.route.empty()) {
    Summary::Route r;
    r.goal_lines = static_cast<int>(sc.task.route.size()) - 1;
    r.max_deviation = max_route_deviation_;
    // Within the clearance the plan keeps all round, the footprint stays clear of obstacles.
    r.deviation_bound = sc.planner.clearance;
    r.final_deviation = distance_to_polyline(sc.task.route, w.com_position());
    r.corner = name_of(sc.planner.corner, corner_names());
    std::size_t lowest = sc.task.route.size(), highest = 0;
    for (const auto& a : sim.agents()) lowest = std::min(lowest, a.segment()), highest = std::max(highest, a.segment());
    r.segments_done_min = static_cast<long long>(lowest);
    r.segments_done_max = static_cast<long long>(highest);
    s.route = r;
  }
  if (sc.task.goal.enabled) {
    Summary::Goal g;
    g.position = sc.task.goal.position;
    g.tolerance = sc.task.goal.tolerance;
    if (sim.goal_time() >= 0.0) g.time = sim.goal_time();
    s.goal = g;
  }
  s.max_attachment_error = max_attachment_error_;
  const RotationPrediction p = predict_rotation(sc);
  const SteadyRotation steady = steady_rotation_equal_shares(sc);
  std::vector<Eigen::Vector2d> own;  // each robot's constant force at v_des, from its estimates
  for (const auto& a : sim.agents()) {
    const Eigen::Vector4d th = a.estimates();
    own.push_back(th.segment<2>(1) + th(3) * nominal_speed(sc) * sim.heading());
  }
  s.prediction = {p.theta_ss, p.error_norm, e.sigma.norm(), p.rho, p.b, p.beta, p.D, p.arm_sum,
                  steady.theta_ss, steady.sigma.norm(), steady_rotation_with_shares(sc, own).theta_ss};
  s.wall_seconds = info.wall_seconds;
  return s;
}

}  // namespace carry::sandbox
