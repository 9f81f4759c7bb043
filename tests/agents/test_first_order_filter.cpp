// The 1/(s + lambda) filter against the closed-form response to a sine.

#include <catch2/catch.hpp>
#include <cmath>

#include "agents/first_order_filter.h"

using carry::agents::FirstOrderFilter;
using Catch::Matchers::WithinAbs;

namespace {

// y' = -lambda y + sin(w t), y(0) = 0.
double sine_response(double lambda, double w, double t) {
  return (lambda * std::sin(w * t) - w * std::cos(w * t) + w * std::exp(-lambda * t)) /
         (lambda * lambda + w * w);
}

double max_error(double lambda, double w, double h, double t_end) {
  FirstOrderFilter<1> f(lambda);
  f.start(FirstOrderFilter<1>::Vector(0.0));
  double worst = 0.0;
  const int n = static_cast<int>(std::lround(t_end / h));
  for (int k = 1; k <= n; ++k) {
    const double t = k * h;
    f.step(FirstOrderFilter<1>::Vector(std::sin(w * t)), h);
    worst = std::max(worst, std::abs(f.output()(0) - sine_response(lambda, w, t)));
    REQUIRE_THAT(f.step_decay(), WithinAbs(std::exp(-lambda * h), 1e-15));
  }
  return worst;
}

}  // namespace

TEST_CASE("agents: first-order filter follows the analytic response to a sine", "[agents][filter]") {
  const double lambda = GENERATE(0.5, 1.0, 4.0);
  const double w = GENERATE(0.3, 2.0);
  // Amplitude of the response is <= 1/sqrt(lambda^2 + w^2); demand far better.
  CHECK(max_error(lambda, w, 0.01, 20.0) < 1e-4);  // amplitude ~0.2-2: 1e-4 is < 0.05 %
}

TEST_CASE("agents: first-order filter error shrinks as h^2", "[agents][filter]") {
  const double e1 = max_error(1.0, 2.0, 0.04, 10.0);
  const double e2 = max_error(1.0, 2.0, 0.02, 10.0);
  const double e3 = max_error(1.0, 2.0, 0.01, 10.0);
  CHECK(e2 < e1 / 3.0);
  CHECK(e3 < e2 / 3.0);
}

TEST_CASE("agents: first-order filter holds a constant input to 1 - e^{-lambda t}", "[agents][filter]") {
  // A constant is linear, so the first-order hold is exact at any step.
  FirstOrderFilter<1> f(2.0);
  f.start(FirstOrderFilter<1>::Vector(3.0));
  double t = 0.0;
  for (double h : {0.5, 0.1, 0.7, 0.01}) {
    f.step(FirstOrderFilter<1>::Vector(3.0), h);
    t += h;
    CHECK_THAT(f.output()(0), WithinAbs(1.5 * (1.0 - std::exp(-2.0 * t)), 1e-12));
  }
}

TEST_CASE("agents: first-order filter rejects bad parameters", "[agents][filter]") {
  CHECK_THROWS_AS(FirstOrderFilter<1>(0.0), std::invalid_argument);
  CHECK_THROWS_AS(FirstOrderFilter<1>(-1.0), std::invalid_argument);
  CHECK_THROWS_AS(FirstOrderFilter<1>(NAN), std::invalid_argument);
  FirstOrderFilter<1> f(1.0);
  f.start(FirstOrderFilter<1>::Vector(0.0));
  CHECK_THROWS_AS(f.step(FirstOrderFilter<1>::Vector(1.0), 0.0), std::invalid_argument);
}
