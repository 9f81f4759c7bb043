#include "sandbox/recording/summary.h"

#include <algorithm>
#include <cerrno>
#include <cmath>
#include <cstdio>
#include <cstring>
#include <stdexcept>

#include "sandbox/model/names.h"
#include "sandbox/model/polyline.h"
#include "sandbox/model/version.h"

namespace carry::sandbox {

namespace {
constexpr double kSettleBand = 0.05;  // the 5 % band of v_des
}

void SummaryRecorder::end(const Simulation& sim, const RunInfo&) {
  max_attachment_error_ = std::max(max_attachment_error_, sim.world().max_attachment_error());
}

void SummaryRecorder::step(const Simulation& sim) {
  const World& w = sim.world();
  const TrackingErrors e = sim.tracking();
  max_drift_ = std::max(max_drift_, std::abs(e.sigma.y()));
  max_rotation_ = std::max(max_rotation_, std::abs(w.payload_angle() - sim.initial_angle()));
  max_attachment_error_ = std::max(max_attachment_error_, w.max_attachment_error());
  const Eigen::Vector2d& c = w.com_position();
  if (std::isfinite(last_com_.x())) path_length_ += (c - last_com_).norm();
  last_com_ = c;
  if (!sim.scenario().task.route.empty())
    max_route_deviation_ = std::max(max_route_deviation_, distance_to_polyline(sim.scenario().task.route, c));
  if (w.obstacle_count() > 0) min_clearance_ = std::min(min_clearance_, w.clearance(std::min(2.0, min_clearance_)));
  const double vd = sim.scenario().task.v_des;
  outside_now_ = std::abs(w.com_velocity().norm() - vd) > kSettleBand * vd;
  if (outside_now_) {
    last_outside_ = w.time();
    ever_outside_ = true;
  }
}

double SummaryRecorder::settle_time(const Simulation& sim) const {
  if (outside_now_) return -1.0;
  return ever_outside_ ? last_outside_ + sim.world().dt() : 0.0;
}

JsonObject SummaryRecorder::to_json(const Simulation& sim, const RunInfo& info) const {
  const World& w = sim.world();
  const Scenario& sc = sim.scenario();
  const TrackingErrors e = sim.tracking();
  const double vd = sc.task.v_des;
  const Eigen::Vector2d v = w.com_velocity();

  // Sum over robots of the Coulomb estimates a_if^ and viscous estimates a_iv^,
  // against the truth of eq. (1)/(4): sum a_if = mu_f m g e_v, sum a_iv = mu_v.
  Eigen::Vector2d af = Eigen::Vector2d::Zero();
  double av = 0.0;
  for (const auto& a : sim.agents()) {
    af += a.estimates().segment<2>(1);
    av += a.estimates()(3);
  }
  const double coulomb_true = sc.floor.mu_f * w.total_mass() * sc.floor.g;

  JsonObject est;
  est.add("coulomb_sum", std::vector<double>{af.x(), af.y()})
      .add("coulomb_sum_norm", af.norm())
      .add("coulomb_sum_along_heading", af.dot(sim.heading()))
      .add("coulomb_true", coulomb_true)
      .add("coulomb_ratio", coulomb_true > 0 ? af.norm() / coulomb_true : NAN)
      .add("viscous_sum", av)
      .add("viscous_true", sc.floor.mu_v);

  JsonObject j;
  j.add("program", "carry").add("version", std::string(kVersion));
  j.add("scenario", sc.source).add("overrides", sc.overrides).add("seed", sc.simulation.seed);
  j.add("controller", sc.controller.gains.law);
  j.add("robots", w.robot_count());
  j.add("simulated_time", w.time()).add("steps", sim.steps()).add("dt", w.dt());
  j.add("completed", sim.finished() && !info.interrupted && !info.diverged && !info.welds_failed);
  j.add("interrupted", info.interrupted).add("diverged", info.diverged).add("welds_failed", info.welds_failed);
  j.add("final_drift", e.sigma.y()).add("max_drift", max_drift_);
  j.add("final_sigma_x", e.sigma.x());
  j.add("total_rotation", w.payload_angle() - sim.initial_angle());
  j.add("total_rotation_deg", (w.payload_angle() - sim.initial_angle()) * 180.0 / M_PI);
  j.add("max_rotation", max_rotation_);
  j.add("final_speed", v.norm());
  j.add("final_speed_error", std::abs(v.norm() - vd));
  j.add("final_speed_error_fraction", std::abs(v.norm() - vd) / vd);
  j.add("final_velocity_error", (v - vd * sim.heading()).norm());
  j.add("final_angular_velocity", w.payload_angular_velocity());
  const double settle = settle_time(sim);
  if (settle >= 0) j.add("time_within_5pct", settle);
  else j.add_null("time_within_5pct");
  j.add("estimates", est);
  j.add("path_length", path_length_);
  JsonObject obs;
  obs.add("count", w.obstacle_count());
  obs.add("contacts", w.contact_count()).add("contact_impulse", w.contact_impulse());
  if (w.obstacle_count() > 0 && std::isfinite(min_clearance_)) obs.add("min_clearance", min_clearance_);
  else obs.add_null("min_clearance");
  obs.add("avoidance", sc.avoidance.enabled);
  obs.add("windup", name_of(sc.avoidance.windup, windup_names()));
  j.add("obstacles", obs);
  if (!sc.task.route.empty()) {
    JsonObject r;
    r.add("goal_lines", static_cast<int>(sc.task.route.size()) - 1);
    r.add("max_deviation", max_route_deviation_);
    // Within the clearance the plan keeps all round, the footprint stays clear of obstacles.
    r.add("deviation_bound", sc.planner.clearance);
    r.add("within_bound", max_route_deviation_ < sc.planner.clearance);
    r.add("final_deviation", distance_to_polyline(sc.task.route, w.com_position()));
    r.add("corner", name_of(sc.planner.corner, corner_names()));
    std::size_t lowest = sc.task.route.size(), highest = 0;
    for (const auto& a : sim.agents()) lowest = std::min(lowest, a.segment()), highest = std::max(highest, a.segment());
    r.add("segments_done_min", static_cast<long long>(lowest)).add("segments_done_max", static_cast<long long>(highest));
    j.add("route", r);
  }
  if (sc.task.goal.enabled) {
    JsonObject g;
    g.add("position", std::vector<double>{sc.task.goal.position.x(), sc.task.goal.position.y()});
    g.add("tolerance", sc.task.goal.tolerance);
    g.add("reached", sim.goal_time() >= 0.0);
    if (sim.goal_time() >= 0.0) g.add("time", sim.goal_time());
    else g.add_null("time");
    j.add("goal", g);
  }
  j.add("max_attachment_error", max_attachment_error_);
  j.add("wall_seconds", info.wall_seconds);
  j.add("realtime_factor", info.wall_seconds > 0 ? w.time() / info.wall_seconds : NAN);
  return j;
}

}  // namespace carry::sandbox
