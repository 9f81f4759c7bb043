#pragma once
// The filtered linear parametrization of one robot's input power, eqs. (17)-(19):
//   u_i^T x_i' = v_i Theta_i,  v_i = [x_i'.x_i'', x_i', y_i', |x_i'|^2],
//   zeta_i = w_i Theta_i,      zeta_i = F[u_i^T x_i'], w_i = F[v_i],  F = 1/(s + lambda).
// The first entry of w_i is F[q'] with q = |x_i'|^2 / 2, computed as
//   F[q'](t) = q(t) - lambda F[q](t) - e^{-lambda t} q(0),   F[q] = F[|x_i'|^2] / 2,
// so the robot's acceleration is never measured or differentiated.

#include <Eigen/Core>

#include "agents/first_order_filter.h"

namespace carry::agents {

class AgentBatch;

class PowerRegressor {
 public:
  explicit PowerRegressor(double lambda);

  /// First sample: own velocity and own input power u_i^T x_i' [W].
  void start(const Eigen::Vector2d& velocity, double power);
  /// Next sample, h > 0 seconds later.
  void update(const Eigen::Vector2d& velocity, double power, double h);

  /// w_i, the filtered regressor (1 x 4), eq. (19).
  Eigen::RowVector4d w() const;
  /// zeta_i, the filtered input power, eq. (19).
  double zeta() const { return filter_.output()(3); }

 private:
  friend class AgentBatch;  // keeps the regressors of a team of plain agents side by side
  static Eigen::Vector4d signals(const Eigen::Vector2d& v, double power);

  double lambda_;
  double q_ = 0.0;   // |x'|^2 / 2 now
  double initial_ = 0.0;  // e^{-lambda t} q(0): what remains of the initial kinetic energy term
  // Filtered [x', y', |x'|^2, u^T x'].
  FirstOrderFilter<4> filter_;
};

}  // namespace carry::agents
