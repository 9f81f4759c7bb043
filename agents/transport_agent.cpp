#include "agents/transport_agent.h"

#include "agents/repulsive_term.h"

#include <cmath>
#include <sstream>
#include <stdexcept>

namespace carry::agents {

std::string adaptation_name(Adaptation a) {
  switch (a) {
    case Adaptation::None: return "pi";
    case Adaptation::TrackingError: return "teb";
    case Adaptation::PredictionError: return "peb";
    case Adaptation::Composite: return "composite";
  }
  return "?";
}

namespace {

[[noreturn, gnu::cold, gnu::noinline]] void fail(const char* what, double value) {
  std::ostringstream msg;
  msg << "TransportAgent: " << what << ", got " << value;
  throw std::invalid_argument(msg.str());
}

// Inline and allocation-free on the hot path; the message is built only on failure.
inline void require(bool ok, const char* what, double value) {
  if (__builtin_expect(!ok, 0)) fail(what, value);
}

}  // namespace

TransportAgent::TransportAgent(const AgentConfig& config)
    : config_(config),
      target_velocity_(config.task.v_des *
                       (config.task.route.empty() ? config.task.heading : config.task.route.front().heading)),
      regressor_(config.gains.lambda),
      theta_(config.gains.theta0) {
  const Adaptation a = config.gains.adaptation;
  tracking_term_ = a == Adaptation::TrackingError || a == Adaptation::Composite;
  prediction_term_ = a == Adaptation::PredictionError || a == Adaptation::Composite;
  adapts_ = tracking_term_ || prediction_term_;
  const auto& g = config.gains;
  require(std::isfinite(g.k) && g.k > 0.0, "k must be finite and > 0", g.k);
  require(std::isfinite(g.k_i) && g.k_i >= 0.0, "k_i must be finite and >= 0", g.k_i);
  for (int j = 0; j < 4; ++j) {
    require(std::isfinite(g.gamma(j)) && g.gamma(j) > 0.0, "gamma entries must be finite and > 0",
            g.gamma(j));
    require(std::isfinite(g.theta0(j)), "theta0 entries must be finite", g.theta0(j));
  }
  const auto& av = config.avoidance;
  if (av.enabled) {
    require(std::isfinite(av.gain) && av.gain > 0.0, "avoidance gain must be finite and > 0", av.gain);
    require(std::isfinite(av.influence) && av.influence > 0.0, "avoidance influence must be finite and > 0",
            av.influence);
    require(std::isfinite(av.max_force) && av.max_force >= 0.0, "avoidance max_force must be >= 0", av.max_force);
  }
  require(std::isfinite(config.task.v_des) && config.task.v_des > 0.0,
          "v_des must be finite and > 0", config.task.v_des);
  const double n = config.task.heading.norm();
  require(std::isfinite(n) && std::abs(n - 1.0) < 1e-9, "heading must be a unit vector, norm", n);
  for (const auto& line : config.task.route) {
    require(std::isfinite(line.length) && line.length > 0.0, "goal line lengths must be > 0", line.length);
    require(std::abs(line.heading.norm() - 1.0) < 1e-9, "goal line headings must be unit vectors, norm",
            line.heading.norm());
  }
}

void TransportAgent::set_config(const AgentConfig& config) {
  TransportAgent check(config);  // validates exactly as the constructor does
  const bool lambda_changed = config.gains.lambda != config_.gains.lambda;
  config_ = config;
  tracking_term_ = check.tracking_term_;
  prediction_term_ = check.prediction_term_;
  adapts_ = check.adapts_;
  if (lambda_changed) {
    regressor_ = PowerRegressor(config.gains.lambda);  // a new filter starts from the next sample
    started_ = false;
  }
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
  switch (config_.task.corner) {
    case CornerIntegral::Carry:
      break;
    case CornerIntegral::Reset:
      integral_.setZero();
      s_prev_ = v_prev_ - target_velocity_;  // the trapezoid restarts from the new line's error
      break;
    case CornerIntegral::Rotate: {
      if (segment_ >= route.size()) break;  // stopping: no new direction to turn to
      const Eigen::Vector2d& a = route[before].heading;
      const Eigen::Vector2d& b = route[segment_].heading;
      // The rotation taking the old heading onto the new one.
      const double c = a.dot(b), s = a.x() * b.y() - a.y() * b.x();
      Eigen::Matrix2d r;
      r << c, -s, s, c;
      integral_ = r * integral_;
      const Eigen::Vector2d af = r * theta_.segment<2>(1);
      theta_.segment<2>(1) = af;
      s_prev_ = v_prev_ - target_velocity_;
      break;
    }
  }
}

Eigen::Vector2d TransportAgent::act(const Measurement& m) {
  const Eigen::Vector2d& v = m.velocity;
  require(std::isfinite(v.x()) && std::isfinite(v.y()), "measured velocity must be finite, x", v.x());
  require(std::isfinite(m.last_force.x()) && std::isfinite(m.last_force.y()),
          "last force must be finite, x", m.last_force.x());

  if (!started_) {
    v_prev_ = v;
  } else {
    const double h = m.dt;
    require(std::isfinite(h) && h > 0.0, "dt must be finite and > 0", h);
    if (!config_.task.route.empty()) {  // odometry serves only to follow goal lines
      odometry_ += 0.5 * h * (v_prev_ + v);
      follow_route();
    }
    v_prev_ = v;
  }

  const Eigen::Vector2d s = v - target_velocity_;
  const double power = m.last_force.dot(v);  // input power u_i^T x_i', eq. (17)

  if (!started_) {
    regressor_.start(v, power);
    started_ = true;
  } else {
    const double h = m.dt;
    if (adapts_) regressor_.update(v, power, h);
    if (!frozen_) {
      integral_ += 0.5 * h * (s_prev_ + s);  // trapezoidal int_0^t s_i
      theta_ += h * theta_rate_;             // explicit Euler of eq. (21)
    }
  }
  s_prev_ = s;

  // The repulsive term, from this robot's own range readings only (repulsive_term.h).
  const auto& av = config_.avoidance;
  repulsion_ = repulsive_force(m.ranges, av);
  frozen_ = av.enabled && av.windup == Windup::Freeze && obstacle_within_influence(m.ranges, av);

  // eq. (3), plus the repulsive term
  const auto& g = config_.gains;
  const Eigen::Vector2d u =
      -g.k * s - g.k_i * integral_ + theta_.segment<2>(1) + theta_(3) * v + repulsion_;
  if (!adapts_) return u;

  // eq. (20)
  const Eigen::RowVector4d w = regressor_.w();
  const double e = w(0) * theta_(0) + w(1) * theta_(1) + w(2) * theta_(2) + w(3) * theta_(3) - regressor_.zeta();
  prediction_error_ = e;

  // eq. (21)-(22): Y_i^T s_i = [0, s_x, s_y, x_i'^T s_i]. Written out element by
  // element: Eigen's temporaries here cost a third of the controller's time.
  const double t = tracking_term_ ? 1.0 : 0.0, p = prediction_term_ ? e : 0.0;
  const auto& gm = g.gamma;
  theta_rate_(0) = -gm(0) * (p * w(0));
  theta_rate_(1) = -gm(1) * (t * s.x() + p * w(1));
  theta_rate_(2) = -gm(2) * (t * s.y() + p * w(2));
  theta_rate_(3) = -gm(3) * (t * (v.x() * s.x() + v.y() * s.y()) + p * w(3));
  return u;
}

}  // namespace carry::agents
