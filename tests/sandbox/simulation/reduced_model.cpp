#include "sandbox/simulation/reduced_model.h"

#include <cmath>
#include <stdexcept>

#include "obstacles/obstacle.h"
#include "obstacles/random.h"

namespace carry::test {

namespace {

Eigen::Matrix2d rotation(double a) {
  Eigen::Matrix2d r;
  r << std::cos(a), -std::sin(a), std::sin(a), std::cos(a);
  return r;
}

}  // namespace

ReducedModel::ReducedModel(const sandbox::Scenario& s) : scenario_(s) {
  if (!s.course.obstacles.empty() || s.floor.coulomb_moment_arm != 0.0)
    throw std::invalid_argument("ReducedModel: obstacle-free scenarios in the paper's mode only");
  for (const auto& f : s.team.failures)
    if (f.mode == sandbox::FailureMode::Detach) throw std::invalid_argument("ReducedModel: no detaching robots");
  const auto& p = s.payload;
  const auto& r = s.robots;
  const int n = static_cast<int>(r.attach.size());
  std::vector<double> mr(n, r.mass);
  if (!r.masses.empty()) mr = r.masses;
  m_ = p.mass;
  Eigen::Vector2d c = Eigen::Vector2d::Zero();  // the payload's centre is its frame's origin
  for (int i = 0; i < n; ++i) m_ += mr[i], c += mr[i] * r.attach[i];
  c /= m_;
  J_ = p.inertia + p.mass * c.squaredNorm();
  for (int i = 0; i < n; ++i) {
    J_ += 0.5 * mr[i] * r.radius * r.radius + mr[i] * (r.attach[i] - c).squaredNorm();
    local_arms_.push_back(r.attach[i] - c);
  }
  const int gx = s.floor.support_grid.x(), gy = s.floor.support_grid.y();
  for (int i = 0; i < gx; ++i)
    for (int j = 0; j < gy; ++j) {
      support_.push_back(Eigen::Vector2d(p.size.x() * (2 * i + 1 - gx) / (2.0 * gx), p.size.y() * (2 * j + 1 - gy) / (2.0 * gy)) - c);
      support_mass_.push_back(p.mass / (gx * gy));
    }
  for (int i = 0; i < n; ++i) support_.push_back(local_arms_[i]), support_mass_.push_back(mr[i]);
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
  for (int i = 0; i < n; ++i) agents_.emplace_back(sandbox::agent_config(s, i));
  for (int i = 0; i < n; ++i) {  // robot i's own scale factor: N(1, scale_error^2) from its stream 2000 + i
    const double sigma = sandbox::robot_hardware(s.team, s.controller.gains, i).velocity_sensor.scale_error;
    obstacles::Rng rng(obstacles::substream(s.simulation.seed, 2000 + static_cast<std::uint64_t>(i)));
    scales_.push_back(sigma > 0.0 ? 1.0 + sigma * obstacles::normal(rng) : 1.0);
  }
  forces_.assign(r.attach.size(), Eigen::Vector2d::Zero());
}

Eigen::Vector2d ReducedModel::arm(int i) const { return rotation(theta_) * local_arms_[i]; }

Eigen::Vector2d ReducedModel::robot_velocity(int i) const {
  const Eigen::Vector2d r = arm(i);
  return v_ + w_ * Eigen::Vector2d(-r.y(), r.x());
}

void ReducedModel::patch_friction(double& limit, Eigen::Vector2d& centroid, Eigen::Vector2d& viscous,
                                  double& moment) const {
  const auto& floor = scenario_.floor;
  double weighted = 0.0;
  Eigen::Vector2d first = Eigen::Vector2d::Zero();
  viscous.setZero();
  moment = 0.0;
  for (std::size_t j = 0; j < support_.size(); ++j) {
    const Eigen::Vector2d r = rotation(theta_) * support_[j];
    double mu_f = floor.mu_f, mu_v = floor.mu_v;
    for (const auto& patch : floor.patches)
      if (obstacles::contains(patch.region, x_ + r)) mu_f = patch.mu_f, mu_v = patch.mu_v;
    weighted += mu_f * support_mass_[j];
    first += mu_f * support_mass_[j] * r;
    const Eigen::Vector2d f = -(mu_v - floor.mu_v) * support_mass_[j] / m_ * (v_ + w_ * Eigen::Vector2d(-r.y(), r.x()));
    viscous += f;
    moment += r.x() * f.y() - r.y() * f.x();
  }
  limit = weighted * floor.g;
  centroid = weighted > 0 ? Eigen::Vector2d(first / weighted) : Eigen::Vector2d::Zero();
}

void ReducedModel::step() {
  const double t = time();
  if (until_tick_ == 0) {
    for (int i = 0; i < static_cast<int>(agents_.size()); ++i) {
      agents::Measurement m;
      m.velocity = scales_[i] * robot_velocity(i);
      m.last_force = forces_[i];
      m.t = t;
      m.dt = control_every_ * h_;
      Eigen::Vector2d u = agents_[i].act(m);
      const auto hw = sandbox::robot_hardware(scenario_.team, scenario_.controller.gains, i);
      if (hw.max_force > 0.0 && u.norm() > hw.max_force) u *= hw.max_force / u.norm();
      if (hw.failure && t >= hw.failure->time)
        u = hw.failure->mode == sandbox::FailureMode::Constant ? hw.failure->force : Eigen::Vector2d::Zero();
      forces_[i] = u;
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
  double limit = limit_, extra_moment = 0.0;
  Eigen::Vector2d centroid = Eigen::Vector2d::Zero(), extra = Eigen::Vector2d::Zero();
  if (!scenario_.floor.patches.empty()) patch_friction(limit, centroid, extra, extra_moment);
  u += extra;
  torque += extra_moment;
  // Coulomb with stiction: what would bring v to rest over this step, if the floor can give it.
  Eigen::Vector2d coulomb = -(u + m_ * v_ / h_);
  if (coulomb.norm() > limit) coulomb = -limit * (v_ + h_ * u / m_).normalized();
  torque += centroid.x() * coulomb.y() - centroid.y() * coulomb.x();
  v_ = (v_ + h_ * (u + coulomb) / m_) / (1.0 + h_ * c_);
  w_ = (w_ + h_ * torque / J_) / (1.0 + h_ * c_);
  distance_ += h_ * scenario_.task.profile.at(scenario_.task.v_des, t + h_);  // right sum, as x += h v(t + h)
  x_ += h_ * v_;
  theta_ += h_ * w_;
  ++steps_;
}

Eigen::Vector2d ReducedModel::sigma() const {
  const Eigen::Vector2d dx = x_ - x0_ - distance_ * heading_;
  return {dx.dot(heading_), heading_.x() * dx.y() - heading_.y() * dx.x()};
}

}  // namespace carry::test
