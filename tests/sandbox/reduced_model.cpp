#include "sandbox/reduced_model.h"

#include <cmath>
#include <stdexcept>

namespace carry::test {

namespace {

Eigen::Matrix2d rotation(double a) {
  Eigen::Matrix2d r;
  r << std::cos(a), -std::sin(a), std::sin(a), std::cos(a);
  return r;
}

}  // namespace

ReducedModel::ReducedModel(const sandbox::Scenario& s) {
  if (!s.course.obstacles.empty() || s.floor.coulomb_moment_arm != 0.0)
    throw std::invalid_argument("ReducedModel: obstacle-free scenarios in the paper's mode only");
  const auto& p = s.payload;
  const auto& r = s.robots;
  const double n = static_cast<double>(r.attach.size());
  m_ = p.mass + n * r.mass;
  Eigen::Vector2d c = Eigen::Vector2d::Zero();  // the payload's centre is its frame's origin
  for (const auto& a : r.attach) c += r.mass * a;
  c /= m_;
  J_ = p.inertia + p.mass * c.squaredNorm();
  for (const auto& a : r.attach) {
    J_ += 0.5 * r.mass * r.radius * r.radius + r.mass * (a - c).squaredNorm();
    local_arms_.push_back(a - c);
  }
  c_ = s.floor.mu_v / m_;
  limit_ = s.floor.mu_f * m_ * s.floor.g;
  h_ = s.simulation.dt;
  total_steps_ = std::llround(s.simulation.duration / h_);
  if (s.controller.control_dt > 0.0) control_every_ = static_cast<int>(std::llround(s.controller.control_dt / h_));
  theta_ = p.angle;
  w_ = p.angular_velocity;
  x_ = x0_ = p.position + rotation(theta_) * c;
  v_ = p.velocity;
  const agents::AgentConfig config = sandbox::agent_config(s);
  heading_ = config.task.heading;
  v_des_ = config.task.v_des;
  agents_.assign(r.attach.size(), agents::TransportAgent(config));
  forces_.assign(r.attach.size(), Eigen::Vector2d::Zero());
}

Eigen::Vector2d ReducedModel::arm(int i) const { return rotation(theta_) * local_arms_[i]; }

Eigen::Vector2d ReducedModel::robot_velocity(int i) const {
  const Eigen::Vector2d r = arm(i);
  return v_ + w_ * Eigen::Vector2d(-r.y(), r.x());
}

void ReducedModel::step() {
  if (until_tick_ == 0) {
    for (int i = 0; i < static_cast<int>(agents_.size()); ++i) {
      agents::Measurement m;
      m.velocity = robot_velocity(i);
      m.last_force = forces_[i];
      m.t = time();
      m.dt = control_every_ * h_;
      forces_[i] = agents_[i].act(m);
    }
    until_tick_ = control_every_;
  }
  --until_tick_;

  Eigen::Vector2d u = Eigen::Vector2d::Zero();
  double torque = 0.0;
  for (int i = 0; i < static_cast<int>(agents_.size()); ++i) {
    const Eigen::Vector2d r = arm(i);
    u += forces_[i];
    torque += r.x() * forces_[i].y() - r.y() * forces_[i].x();
  }
  // Coulomb with stiction: what would bring v to rest over this step, if the floor can give it.
  Eigen::Vector2d coulomb = -(u + m_ * v_ / h_);
  if (coulomb.norm() > limit_) coulomb = -limit_ * (v_ + h_ * u / m_).normalized();
  v_ = (v_ + h_ * (u + coulomb) / m_) / (1.0 + h_ * c_);
  w_ = (w_ + h_ * torque / J_) / (1.0 + h_ * c_);
  x_ += h_ * v_;
  theta_ += h_ * w_;
  ++steps_;
}

Eigen::Vector2d ReducedModel::sigma() const {
  const Eigen::Vector2d dx = x_ - x0_ - v_des_ * time() * heading_;
  return {dx.dot(heading_), heading_.x() * dx.y() - heading_.y() * dx.x()};
}

}  // namespace carry::test
