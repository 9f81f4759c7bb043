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
      target_velocity_(config.task.v_des * config.task.heading),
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
}

Eigen::Vector2d TransportAgent::act(const Measurement& m) {
  const Eigen::Vector2d& v = m.velocity;
  require(std::isfinite(v.x()) && std::isfinite(v.y()), "measured velocity must be finite, x", v.x());
  require(std::isfinite(m.last_force.x()) && std::isfinite(m.last_force.y()),
          "last force must be finite, x", m.last_force.x());

  const Eigen::Vector2d s = v - target_velocity_;
  const double power = m.last_force.dot(v);  // input power u_i^T x_i', eq. (17)

  if (!started_) {
    regressor_.start(v, power);
    started_ = true;
  } else {
    const double h = m.dt;
    require(std::isfinite(h) && h > 0.0, "dt must be finite and > 0", h);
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
  prediction_error_ = w.dot(theta_) - regressor_.zeta();

  // eq. (21)-(22): Y_i^T s_i = [0, s_x, s_y, x_i'^T s_i].
  Eigen::Vector4d drive = Eigen::Vector4d::Zero();
  if (tracking_term_) drive += Eigen::Vector4d(0.0, s.x(), s.y(), v.dot(s));
  if (prediction_term_) drive += w.transpose() * prediction_error_;
  theta_rate_ = -g.gamma.cwiseProduct(drive);
  return u;
}

}  // namespace carry::agents
