#include "agents/transport_agent.h"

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

void require(bool ok, const std::string& what, double value) {
  if (ok) return;
  std::ostringstream msg;
  msg << "TransportAgent: " << what << ", got " << value;
  throw std::invalid_argument(msg.str());
}

}  // namespace

TransportAgent::TransportAgent(const AgentConfig& config)
    : config_(config), regressor_(config.gains.lambda), theta_(config.gains.theta0) {
  const auto& g = config.gains;
  require(std::isfinite(g.k) && g.k > 0.0, "k must be finite and > 0", g.k);
  require(std::isfinite(g.k_i) && g.k_i >= 0.0, "k_i must be finite and >= 0", g.k_i);
  for (int j = 0; j < 4; ++j) {
    require(std::isfinite(g.gamma(j)) && g.gamma(j) > 0.0, "gamma entries must be finite and > 0",
            g.gamma(j));
    require(std::isfinite(g.theta0(j)), "theta0 entries must be finite", g.theta0(j));
  }
  require(std::isfinite(config.task.v_des) && config.task.v_des > 0.0,
          "v_des must be finite and > 0", config.task.v_des);
  const double n = config.task.heading.norm();
  require(std::isfinite(n) && std::abs(n - 1.0) < 1e-9, "heading must be a unit vector, norm", n);
}

Eigen::Vector2d TransportAgent::act(const Measurement& m) {
  const Eigen::Vector2d& v = m.velocity;
  require(v.allFinite(), "measured velocity must be finite, x", v.x());
  require(m.last_force.allFinite(), "last force must be finite, x", m.last_force.x());

  const Eigen::Vector2d s = v - config_.task.v_des * config_.task.heading;
  const double power = m.last_force.dot(v);  // input power u_i^T x_i', eq. (17)

  if (!started_) {
    regressor_.start(v, power);
    started_ = true;
  } else {
    const double h = m.dt;
    require(std::isfinite(h) && h > 0.0, "dt must be finite and > 0", h);
    regressor_.update(v, power, h);
    integral_ += 0.5 * h * (s_prev_ + s);  // trapezoidal int_0^t s_i
    theta_ += h * theta_rate_;             // explicit Euler of eq. (21)
  }

  // eq. (20)
  const Eigen::RowVector4d w = regressor_.w();
  prediction_error_ = w.dot(theta_) - regressor_.zeta();

  // eq. (21)-(22): Y_i^T s_i = [0, s_x, s_y, x_i'^T s_i].
  const Adaptation a = config_.gains.adaptation;
  Eigen::Vector4d drive = Eigen::Vector4d::Zero();
  if (a == Adaptation::TrackingError || a == Adaptation::Composite)
    drive += Eigen::Vector4d(0.0, s.x(), s.y(), v.dot(s));
  if (a == Adaptation::PredictionError || a == Adaptation::Composite)
    drive += w.transpose() * prediction_error_;
  theta_rate_ = -config_.gains.gamma.cwiseProduct(drive);

  s_prev_ = s;

  // eq. (3)
  const auto& g = config_.gains;
  return -g.k * s - g.k_i * integral_ + theta_.segment<2>(1) + theta_(3) * v;
}

}  // namespace carry::agents
