#include "agents/composite_law.h"

#include <cmath>
#include <stdexcept>

namespace carry::agents {

const ParamTable& composite_law_table() {
  static const ParamTable t = {
      {"k", "N s/m", ParamRange::positive(), {0.2}, "proportional gain K = k I of eq. (3)"},
      {"k_i", "N/m", ParamRange::non_negative(), {0.01}, "integral gain K_I = k_I I of eq. (3)"},
      {"gamma", "", ParamRange::positive(), {0.6, 0.6, 0.6, 0.6},
       "adaptation gains Gamma = diag(gamma) for [m, a_fx, a_fy, a_v] of eq. (21)"},
      {"lambda", "1/s", ParamRange::positive(), {1.0}, "pole of the 1/(s + lambda) regressor filter, eqs. (17)-(19)"},
      {"theta0", "kg, N, N, N s/m", ParamRange::any(), {0.0, 0.0, 0.0, 0.0},
       "initial estimates Theta_i(0) = [m_i, a_ifx, a_ify, a_iv]", false, false},
      {"coulomb_bound", "N", ParamRange::non_negative(), {0.0},
       "the Coulomb estimate [a_ifx, a_ify] projected onto the disc of this radius after each step of eq. (21) "
       "(a bound on a robot's share, assumed known); 0: none"},
  };
  return t;
}

std::vector<std::pair<std::string, ControlLawFactory>> composite_laws() {
  std::vector<std::pair<std::string, ControlLawFactory>> laws;
  for (Adaptation a : {Adaptation::Composite, Adaptation::TrackingError, Adaptation::PredictionError, Adaptation::None})
    laws.emplace_back(adaptation_name(a), [a](const Params& p) { return std::make_unique<CompositeLaw>(a, p); });
  return laws;
}

std::string adaptation_name(Adaptation a) {
  switch (a) {
    case Adaptation::None: return "pi";
    case Adaptation::TrackingError: return "teb";
    case Adaptation::PredictionError: return "peb";
    case Adaptation::Composite: return "composite";
  }
  return "?";
}

CompositeLaw::CompositeLaw(Adaptation adaptation, const Params& params)
    : adaptation_(adaptation),
      k_(params.number("k")),
      k_i_(params.number("k_i")),
      lambda_(params.number("lambda")),
      coulomb_bound_(params.number("coulomb_bound")),
      gamma_(params.vec4("gamma")),
      regressor_(lambda_),
      theta_(params.vec4("theta0")) {
  tracking_term_ = adaptation == Adaptation::TrackingError || adaptation == Adaptation::Composite;
  prediction_term_ = adaptation == Adaptation::PredictionError || adaptation == Adaptation::Composite;
  adapts_ = tracking_term_ || prediction_term_;
}

void CompositeLaw::set_params(const Params& params) {
  const double lambda = params.number("lambda");
  if (lambda != lambda_) {
    regressor_ = PowerRegressor(lambda);  // a new filter starts from the next sample
    started_ = false;
  }
  lambda_ = lambda;
  k_ = params.number("k");
  k_i_ = params.number("k_i");
  coulomb_bound_ = params.number("coulomb_bound");
  gamma_ = params.vec4("gamma");
}

void CompositeLaw::corner(CornerIntegral rule, const Eigen::Matrix2d& turn, const Eigen::Vector2d& target) {
  switch (rule) {
    case CornerIntegral::Carry:
      break;
    case CornerIntegral::Reset:
      integral_.setZero();
      s_prev_ = v_prev_ - target;  // the trapezoid restarts from the new line's error
      break;
    case CornerIntegral::Rotate: {
      if (target.isZero()) break;  // stopping: no new direction to turn to
      integral_ = turn * integral_;
      const Eigen::Vector2d af = turn * theta_.segment<2>(1);
      theta_.segment<2>(1) = af;
      s_prev_ = v_prev_ - target;
      break;
    }
  }
}

void CompositeLaw::project_coulomb() {
  // Projection (Ioannou & Sun, Robust Adaptive Control, 4.11.3): an estimate that leaves the
  // disc |a_f| <= bound is put back on its edge. With the true share inside the disc (and
  // gamma the same for a_fx and a_fy) the step moves the estimate no farther from it, so the
  // Lyapunov argument of eq. (21) holds; and a robot that stands against
  // something cannot wind its push up beyond the bound.
  const double n = theta_.segment<2>(1).norm();
  if (n > coulomb_bound_) theta_.segment<2>(1) *= coulomb_bound_ / n;
}

Eigen::Vector2d CompositeLaw::act(const Measurement& m, const Eigen::Vector2d& target, bool hold) {
  const Eigen::Vector2d& v = m.velocity;
  const Eigen::Vector2d s = v - target;
  const double power = m.last_force.dot(v);  // input power u_i^T x_i', eq. (17)

  if (!started_) {
    regressor_.start(v, power);
    started_ = true;
  } else {
    const double h = m.dt;
    if (adapts_) regressor_.update(v, power, h);
    if (!hold) {
      integral_ += 0.5 * h * (s_prev_ + s);  // trapezoidal int_0^t s_i
      theta_ += h * theta_rate_;             // explicit Euler of eq. (21)
      if (coulomb_bound_ > 0.0) project_coulomb();
    }
  }
  s_prev_ = s;
  v_prev_ = v;

  // eq. (3)
  const Eigen::Vector2d u = -k_ * s - k_i_ * integral_ + theta_.segment<2>(1) + theta_(3) * v;
  if (!adapts_) return u;

  // eq. (20)
  const Eigen::RowVector4d w = regressor_.w();
  const double e = w(0) * theta_(0) + w(1) * theta_(1) + w(2) * theta_(2) + w(3) * theta_(3) - regressor_.zeta();
  prediction_error_ = e;

  // eq. (21)-(22): Y_i^T s_i = [0, s_x, s_y, x_i'^T s_i]. Written out element by
  // element: Eigen's temporaries here cost a third of the controller's time.
  const double t = tracking_term_ ? 1.0 : 0.0, p = prediction_term_ ? e : 0.0;
  const auto& gm = gamma_;
  theta_rate_(0) = -gm(0) * (p * w(0));
  theta_rate_(1) = -gm(1) * (t * s.x() + p * w(1));
  theta_rate_(2) = -gm(2) * (t * s.y() + p * w(2));
  theta_rate_(3) = -gm(3) * (t * (v.x() * s.x() + v.y() * s.y()) + p * w(3));
  return u;
}

}  // namespace carry::agents
