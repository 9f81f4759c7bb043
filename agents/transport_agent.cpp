#include "agents/transport_agent.h"

#include <cmath>
#include <stdexcept>

#include "agents/checks.h"

namespace carry::agents {

namespace {

inline void require(bool ok, const char* what, double value) { detail::require(ok, "TransportAgent", what, value); }

void check_task(const TransportTask& task) {
  require(std::isfinite(task.v_des) && task.v_des > 0.0, "v_des must be finite and > 0", task.v_des);
  const double n = task.heading.norm();
  require(std::isfinite(n) && std::abs(n - 1.0) < 1e-9, "heading must be a unit vector, norm", n);
  for (const auto& line : task.route) {
    require(std::isfinite(line.length) && line.length > 0.0, "goal line lengths must be > 0", line.length);
    require(std::abs(line.heading.norm() - 1.0) < 1e-9, "goal line headings must be unit vectors, norm",
            line.heading.norm());
  }
}

}  // namespace

TransportAgent::TransportAgent(const AgentConfig& config)
    : config_(config),
      law_(make_control_law(config.gains)),
      target_velocity_(config.task.v_des *
                       (config.task.route.empty() ? config.task.heading : config.task.route.front().heading)) {
  check_task(config.task);
  set_avoidance();
}

TransportAgent::TransportAgent(const TransportAgent& o)
    : config_(o.config_),
      law_(o.law_->clone()),
      avoidance_(o.avoidance_ ? o.avoidance_->clone() : nullptr),
      target_velocity_(o.target_velocity_),
      segment_(o.segment_),
      segment_start_(o.segment_start_),
      odometry_(o.odometry_),
      v_prev_(o.v_prev_),
      repulsion_(o.repulsion_),
      frozen_(o.frozen_),
      started_(o.started_) {}

TransportAgent& TransportAgent::operator=(const TransportAgent& o) {
  if (this != &o) *this = TransportAgent(o);
  return *this;
}

TransportAgent::~TransportAgent() = default;

void TransportAgent::set_avoidance() {
  avoidance_ = config_.avoidance.enabled ? make_avoidance_law(config_.avoidance) : nullptr;
}

void TransportAgent::set_config(const AgentConfig& config) {
  check_task(config.task);
  if (config.gains.law != config_.gains.law)
    law_ = make_control_law(config.gains);
  else
    law_->set_gains(config.gains);
  config_ = config;
  set_avoidance();
  const auto& route = config_.task.route;
  const Eigen::Vector2d d = route.empty() ? config_.task.heading
                            : segment_ < route.size() ? route[segment_].heading
                                                      : Eigen::Vector2d::Zero();
  target_velocity_ = config_.task.v_des * d;
}

void TransportAgent::follow_route() {
  const auto& route = config_.task.route;
  const std::size_t before = segment_;
  while (segment_ < route.size() &&
         (odometry_ - segment_start_).dot(route[segment_].heading) >= route[segment_].length) {
    segment_start_ += route[segment_].length * route[segment_].heading;  // the planned corner
    ++segment_;
  }
  if (segment_ == before) return;
  target_velocity_ = segment_ < route.size() ? Eigen::Vector2d(config_.task.v_des * route[segment_].heading)
                                             : Eigen::Vector2d::Zero();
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
  require(std::isfinite(v.x()) && std::isfinite(v.y()), "measured velocity must be finite, x", v.x());
  require(std::isfinite(m.last_force.x()) && std::isfinite(m.last_force.y()),
          "last force must be finite, x", m.last_force.x());
  if (started_) {
    require(std::isfinite(m.dt) && m.dt > 0.0, "dt must be finite and > 0", m.dt);
    if (!config_.task.route.empty()) {  // odometry serves only to follow goal lines
      odometry_ += 0.5 * m.dt * (v_prev_ + v);
      follow_route();
    }
  }
  started_ = true;
  v_prev_ = v;

  Eigen::Vector2d u = law_->act(m, target_velocity_, frozen_);
  // The avoidance term, from this robot's own range readings only.
  repulsion_.setZero();
  frozen_ = false;
  if (avoidance_) {
    repulsion_ = avoidance_->force(m.ranges);
    frozen_ = config_.avoidance.windup == Windup::Freeze && avoidance_->near(m.ranges);
    u += repulsion_;
  }
  return u;
}

}  // namespace carry::agents
