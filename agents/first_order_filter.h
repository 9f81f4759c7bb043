#pragma once
// The 1/(s + lambda) filter of the paper's eq. (19), for a vector of signals.

#include <Eigen/Core>

namespace carry::agents {

class AgentBatch;

/// The weights of one step h of y' = -lambda y + x with x linear over the step:
/// y(h) = decay y(0) + on_previous x(0) + on_next x(h).
struct FilterWeights {
  double decay, on_previous, on_next;
};
FilterWeights filter_weights(double lambda, double h);

/// Exact discretization of y' = -lambda y + x for an input x that varies
/// linearly between samples (first-order hold), so the error is O(h^2) for
/// smooth inputs and no derivative of x is ever taken. Output starts at 0.
template <int N>
class FirstOrderFilter {
 public:
  using Vector = Eigen::Matrix<double, N, 1>;

  explicit FirstOrderFilter(double lambda);

  /// Takes the first input sample; the output stays 0.
  void start(const Vector& x);
  /// Advances by h > 0 to the next input sample x.
  void step(const Vector& x, double h);

  const Vector& output() const { return y_; }
  /// e^{-lambda h} of the last step: how much of the state one step keeps.
  double step_decay() const { return a_; }

 private:
  friend class AgentBatch;  // keeps the filters of a team of plain agents side by side
  void set_step(double h);

  double lambda_;
  double h_ = -1.0;  // step the coefficients below were computed for
  double a_ = 0.0, b_prev_ = 0.0, b_next_ = 0.0;
  Vector y_ = Vector::Zero();
  Vector x_prev_ = Vector::Zero();
};

extern template class FirstOrderFilter<1>;
extern template class FirstOrderFilter<4>;

}  // namespace carry::agents
