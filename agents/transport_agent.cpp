#include "agents/transport_agent.h"

#include <Eigen/Geometry>

#include <cmath>
#include <stdexcept>

#include "agents/checks.h"

namespace carry::agents {

namespace {


inline void require(bool ok, const char* what, double value) { detail::require(ok, "TransportAgent", what, value); }

void check_task(const TransportTask& task) {
  require(std::isfinite(task.v_des) && task.v_des > 0.0, "v_des must be finite and > 0", task.v_des);
  check_speed_profile(task.profile, task.v_des);
  const double n = task.heading.norm();
  require(std::isfinite(n) && std::abs(n - 1.0) < 1e-9, "heading must be a unit vector, norm", n);
  for (const auto& line : task.route) {
    require(std::isfinite(line.length) && line.length > 0.0, "goal line lengths must be > 0", line.length);
    require(std::abs(line.heading.norm() - 1.0) < 1e-9, "goal line headings must be unit vectors, norm",
            line.heading.norm());
  }
}

}  // namespace

TransportAgent::TransportAgent(const AgentConfig& config, const Grasp& grasp)
    : config_(config),
      grasp_(grasp),
      law_(make_control_law(config.gains)),
      direction_(config.task.route.empty() ? config.task.heading : config.task.route.front().heading),
      speed_(config.task.profile.at(config.task.v_des, 0.0)),
      target_velocity_(speed_ * direction_),
      silhouette_(config.avoidance.self_tolerance) {
  check_task(config.task);
  set_avoidance();
}

TransportAgent::TransportAgent(const TransportAgent& o)
    : config_(o.config_),
      grasp_(o.grasp_),
      law_(o.law_->clone()),
      avoidance_(o.avoidance_ ? o.avoidance_->clone() : nullptr),
      safety_(o.safety_),
      direction_(o.direction_),
      speed_(o.speed_),
      target_velocity_(o.target_velocity_),
      segment_(o.segment_),
      segment_start_(o.segment_start_),
      odometry_(o.odometry_),
      v_prev_(o.v_prev_),
      repulsion_(o.repulsion_),
      tracked_velocity_(o.tracked_velocity_),
      mode_(o.mode_),
      steer_(o.steer_),
      frozen_(o.frozen_),
      started_(o.started_),
      heading_start_(o.heading_start_),
      heading_known_(o.heading_known_),
      silhouette_(o.silhouette_),
      learnt_scan_(o.learnt_scan_),
      breach_integral_(o.breach_integral_) {}

TransportAgent& TransportAgent::operator=(const TransportAgent& o) {
  if (this != &o) *this = TransportAgent(o);
  return *this;
}

TransportAgent::~TransportAgent() = default;

void TransportAgent::set_avoidance() {
  avoidance_ = config_.avoidance.enabled ? make_avoidance_law(config_.avoidance) : nullptr;
  set_safety();
}

void TransportAgent::set_safety() {
  const Params safety = safety_params(config_.avoidance.safety);
  safety_.reset();
  if (avoidance_ && safety.flag("enabled")) safety_ = safety_gains(safety);
}

void TransportAgent::set_config(const AgentConfig& config) {
  check_task(config.task);
  if (config.gains.law != config_.gains.law)
    law_ = make_control_law(config.gains);
  else
    law_->set_params(control_law_params(config.gains));
  const bool same_avoidance = avoidance_ && config.avoidance.enabled && config.avoidance.law == config_.avoidance.law;
  if (same_avoidance) avoidance_->set_params(avoidance_law_params(config.avoidance));  // its state carries on
  config_ = config;
  if (same_avoidance)
    set_safety();
  else
    set_avoidance();
  silhouette_.set_tolerance(config_.avoidance.self_tolerance);
  filtered_scan_ = 0;
  const auto& route = config_.task.route;
  direction_ = route.empty() ? config_.task.heading
               : segment_ < route.size() ? route[segment_].heading
                                         : Eigen::Vector2d::Zero();
  target_velocity_ = speed_ * direction_;
}

double TransportAgent::line_offset() const { return line_offset(odometry_); }

double TransportAgent::line_offset(const Eigen::Vector2d& displacement) const {
  const auto& route = config_.task.route;
  if (route.empty()) return config_.task.heading.x() * displacement.y() - config_.task.heading.y() * displacement.x();
  if (segment_ >= route.size()) return 0.0;
  const Eigen::Vector2d& d = route[segment_].heading;
  const Eigen::Vector2d r = displacement - segment_start_;
  return d.x() * r.y() - d.y() * r.x();
}

void TransportAgent::turn_with_steering(const Eigen::Vector2d& tracked) {
  // A steering law turns the tracked heading away from the task's: the friction it
  // meets turns with the motion (eq. 1), so the Coulomb estimate and the integral turn
  // by the change of that angle, as at a goal line's corner with corner: rotate.
  if (tracked.isZero() || target_velocity_.isZero()) return;
  if (steer_ == 0.0 && tracked == target_velocity_) return;  // not steered: no atan2 on the hot path
  const Eigen::Vector2d& a = target_velocity_;
  const double steer = std::atan2(a.x() * tracked.y() - a.y() * tracked.x(), a.dot(tracked));
  const double change = steer - steer_;
  steer_ = steer;
  if (change == 0.0) return;
  const double c = std::cos(change), s = std::sin(change);
  Eigen::Matrix2d turn;
  turn << c, -s, s, c;
  law_->corner(CornerIntegral::Rotate, turn, tracked);
}

const char* TransportAgent::avoidance_mode_name() const { return avoidance_ ? avoidance_->mode_name(mode_) : "off"; }

void TransportAgent::follow_route() {
  const auto& route = config_.task.route;
  const std::size_t before = segment_;
  while (segment_ < route.size() &&
         (odometry_ - segment_start_).dot(route[segment_].heading) >= route[segment_].length) {
    segment_start_ += route[segment_].length * route[segment_].heading;  // the planned corner
    ++segment_;
  }
  if (segment_ == before) return;
  direction_ = segment_ < route.size() ? route[segment_].heading : Eigen::Vector2d::Zero();
  target_velocity_ = speed_ * direction_;
  Eigen::Matrix2d turn = Eigen::Matrix2d::Identity();
  if (segment_ < route.size()) {  // the rotation taking the old heading onto the new one
    const Eigen::Vector2d& a = route[before].heading;
    const Eigen::Vector2d& b = route[segment_].heading;
    const double c = a.dot(b), s = a.x() * b.y() - a.y() * b.x();
    turn << c, -s, s, c;
  }
  law_->corner(config_.task.corner, turn, target_velocity_);
}

Eigen::Vector2d TransportAgent::act(const Measurement& m) {
  const Eigen::Vector2d& v = m.velocity;
  detail::check_readings(v, m.last_force);
  speed_ = config_.task.profile.at(config_.task.v_des, m.t);  // v_des(t) from own clock
  target_velocity_ = speed_ * direction_;
  if (started_) {
    detail::check_step(m.dt);
    odometry_ += 0.5 * m.dt * (v_prev_ + v);
    if (!config_.task.route.empty()) follow_route();
  }
  started_ = true;
  v_prev_ = v;

  // The avoidance law, from this robot's own readings, velocity and odometry only.
  AvoidanceCommand cmd;
  cmd.target_velocity = target_velocity_;
  Eigen::Vector2d brake = Eigen::Vector2d::Zero();  // the safe velocity nearest the own, less it
  if (avoidance_) {
    if (m.has_heading && !heading_known_) heading_start_ = m.heading, heading_known_ = true;
    // The payload's turn since the start, as this robot's compass says (0 without one).
    const double turn = m.has_heading ? std::remainder(m.heading - heading_start_, 2.0 * M_PI) : 0.0;
    AvoidanceInput in;
    in.new_scan = m.range_age == 0.0;
    static const std::vector<RangeReading> kUnread;
    const bool self_filter = config_.avoidance.self_filter && grasp_.known;
    if (self_filter && m.range_scan != 0 && m.range_scan != learnt_scan_) {
      silhouette_.learn(m.ranges, grasp_, turn);
      learnt_scan_ = m.range_scan;
    }
    in.readings = !avoidance_->reads_scan(in.new_scan) ? &kUnread
                  : self_filter                        ? &own_readings(m, turn)
                                                       : &m.ranges;
    in.velocity = v;
    in.target_velocity = target_velocity_;
    in.line_offset = line_offset();
    in.t = m.t;
    if (avoidance_->uses_compass() && m.has_heading) {
      in.rotation = turn;
      in.has_rotation = true;
      // The payload centre's offset from the goal line, the same for every robot of the
      // team whatever it turned: own odometry less the turn of own grasp arm.
      const Eigen::Vector2d arm = grasp_.known ? grasp_.offset : Eigen::Vector2d::Zero();
      in.line_offset = line_offset(odometry_ - (Eigen::Rotation2Dd(in.rotation) * arm - arm));
    }
    in.grasp = &grasp_;
    in.team_in_view = config_.avoidance.self_filter;  // the ring sees the team (sensing.occlusion)
    cmd = avoidance_->act(in);
    if (safety_) {  // avoidance.safety: the tracked velocity kept within the barriers of the own hits
      const auto& readings = self_filter ? own_readings(m, turn) : m.ranges;
      static const std::vector<double> kNoTeam;  // without occlusion the ring does not see the team
      const auto& team = self_filter ? silhouette_.team_distances() : kNoTeam;
      const double speed = std::max(v.norm(), cmd.target_velocity.norm());
      // The hits' constraints once, each velocity filtered against those that can bind it.
      auto all = all_footprint_constraints(readings, grasp_, turn, m.range_age, speed, *safety_, team);
      const bool braking = safety_->brake > 0.0 || safety_->brake_integral > 0.0;
      const auto cs = binding_constraints(braking ? all : std::move(all), cmd.target_velocity);
      cmd.target_velocity = nearest_safe_velocity(cs, cmd.target_velocity);
      // The team moves as the sum of its robots' forces: a robot that sees the team's own
      // velocity break a barrier brakes it, whatever its teammates (which may not see the
      // obstacle) push.
      if (braking) {
        auto own = binding_constraints(std::move(all), v);
        const double cap = safety_->speed_limit * config_.task.v_des;  // speed_limit: one more barrier
        if (cap > 0.0 && v.norm() > cap) own.push_back({v.normalized(), cap});
        brake = nearest_safe_velocity(own, v) - v;
      }
    }
  }
  turn_with_steering(cmd.target_velocity);
  // The integrators are held over the interval that started with an obstacle near (windup:
  // freeze) or with the law asking for it (AvoidanceCommand::hold).
  Eigen::Vector2d u = law_->act(m, cmd.target_velocity, frozen_);
  repulsion_ = cmd.force;
  tracked_velocity_ = cmd.target_velocity;
  mode_ = cmd.mode;
  frozen_ = avoidance_ && ((config_.avoidance.windup == Windup::Freeze && cmd.near) || cmd.hold);
  u += repulsion_;
  if (brake.isZero()) {
    breach_integral_.setZero();  // a new breach starts from nothing
  } else {
    const Eigen::Vector2d e = brake.normalized();
    u -= std::min(0.0, u.dot(e)) * e;  // no push towards the barrier broken
    u += safety_->brake * brake;
    // Over a breach that lasts the brake grows until it holds what pushes the team on: a PI
    // on the barrier, its integral [m] the breach's.
    if (safety_->brake_integral > 0.0) {
      breach_integral_ += m.dt * brake;
      u += safety_->brake_integral * breach_integral_;
    }
  }
  return u;
}

const std::vector<RangeReading>& TransportAgent::own_readings(const Measurement& m, double turn) {
  // A held scan is filtered once; while the silhouette learns, the turn matters too.
  if (m.range_scan == 0 || m.range_scan != filtered_scan_ || !silhouette_.learnt()) {
    filtered_ = &silhouette_.without_team(m.ranges, grasp_, turn);
    filtered_scan_ = m.range_scan;
  }
  return *filtered_;
}

}  // namespace carry::agents
