// Robot placement on the payload's perimeter.

#include <catch2/catch.hpp>

#include "sandbox/model/perimeter.h"

using namespace carry::sandbox;
using Catch::Matchers::WithinAbs;

TEST_CASE("sandbox: perimeter points lie on the rectangle and wrap around", "[sandbox][perimeter]") {
  const Eigen::Vector2d size(2.0, 1.0);
  CHECK(perimeter_length(size) == 6.0);
  CHECK(perimeter_point(size, 0.0).isApprox(Eigen::Vector2d(-1.0, -0.5)));
  CHECK(perimeter_point(size, 2.5).isApprox(Eigen::Vector2d(1.0, 0.0)));
  CHECK(perimeter_point(size, 4.0).isApprox(Eigen::Vector2d(0.0, 0.5)));
  CHECK(perimeter_point(size, 5.5).isApprox(Eigen::Vector2d(-1.0, 0.0)));
  CHECK(perimeter_point(size, 6.0 + 2.5).isApprox(perimeter_point(size, 2.5)));
  for (double s = 0.0; s < 6.0; s += 0.37) CHECK(distance_to_perimeter(size, perimeter_point(size, s)) < 1e-12);
  CHECK_THAT(distance_to_perimeter(size, {0.0, 0.0}), WithinAbs(0.5, 1e-15));
  CHECK_THAT(distance_to_perimeter(size, {1.3, 0.9}), WithinAbs(0.5, 1e-15));
}

TEST_CASE("sandbox: even placement spaces robots equally by arc length", "[sandbox][perimeter]") {
  const Eigen::Vector2d size(2.0, 0.8944);
  const int n = GENERATE(1, 3, 6, 17);
  const auto pts = even_placement(size, n, 0.1);
  REQUIRE(pts.size() == static_cast<std::size_t>(n));
  for (const auto& p : pts) CHECK(distance_to_perimeter(size, p) < 1e-12);
  if (n % 2 == 0)  // s and s + P/2 are mirror images through the centre
    CHECK((pts[0] + pts[n / 2]).norm() < 1e-12);
}

TEST_CASE("sandbox: random placement repeats for a seed and differs across seeds", "[sandbox][perimeter]") {
  const Eigen::Vector2d size(2.0, 0.8944);
  const auto a = random_placement(size, 8, 42), b = random_placement(size, 8, 42);
  const auto c = random_placement(size, 8, 43);
  CHECK(a == b);
  CHECK(a != c);
  for (const auto& p : a) CHECK(distance_to_perimeter(size, p) < 1e-12);
}
