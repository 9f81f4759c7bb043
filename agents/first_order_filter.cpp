#include "agents/first_order_filter.h"

#include <cmath>
#include <stdexcept>
#include <string>

namespace carry::agents {

template <int N>
FirstOrderFilter<N>::FirstOrderFilter(double lambda) : lambda_(lambda) {
  if (!(lambda > 0.0) || !std::isfinite(lambda))
    throw std::invalid_argument("FirstOrderFilter: lambda must be finite and > 0, got " +
                                std::to_string(lambda));
}

template <int N>
void FirstOrderFilter<N>::start(const Vector& x) {
  y_.setZero();
  x_prev_ = x;
}

FilterWeights filter_weights(double lambda, double h) {
  // y(h) = a y(0) + int_0^h e^{-lambda (h - tau)} x(tau) dtau with x linear in tau:
  // the integral splits into weights on the two end samples.
  const double a = std::exp(-lambda * h);
  const double c = (1.0 - a) / lambda;              // int_0^h e^{-lambda (h-tau)} dtau
  const double d = 1.0 / lambda - c / (lambda * h);  // int_0^h e^{-lambda (h-tau)} tau/h dtau
  return {a, c - d, d};
}

template <int N>
void FirstOrderFilter<N>::set_step(double h) {
  const FilterWeights w = filter_weights(lambda_, h);
  a_ = w.decay;
  b_prev_ = w.on_previous;
  b_next_ = w.on_next;
  h_ = h;
}

template <int N>
void FirstOrderFilter<N>::step(const Vector& x, double h) {
  if (!(h > 0.0) || !std::isfinite(h))
    throw std::invalid_argument("FirstOrderFilter: step must be finite and > 0, got " +
                                std::to_string(h));
  if (h != h_) set_step(h);
  y_ = a_ * y_ + b_prev_ * x_prev_ + b_next_ * x;
  x_prev_ = x;
}

template class FirstOrderFilter<1>;
template class FirstOrderFilter<4>;

}  // namespace carry::agents
