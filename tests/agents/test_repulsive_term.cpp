// Properties of the repulsive term over random sensed points (one harness for
// any number of rays), and its place in the agent: only its own readings count.

#include <catch2/catch.hpp>
#include <cmath>

#include "agents/repulsive_term.h"
#include "agents/transport_agent.h"

using namespace carry::agents;
using Catch::Matchers::WithinAbs;

namespace {

FirasGains gains() { return {0.5, 1.2, 0.0}; }

// The same FIRAS term as a robot's avoidance law.
AvoidanceGains avoidance() {
  AvoidanceGains g;
  g.enabled = true;
  g.law = "firas";
  g.laws["firas"].set("gain", 0.5);
  g.laws["firas"].set("influence", 1.2);
  return g;
}

std::vector<RangeReading> one_point(double angle, double distance, int rays) {
  std::vector<RangeReading> r(rays);
  for (int j = 0; j < rays; ++j) r[j].direction = {std::cos(2 * M_PI * j / rays), std::sin(2 * M_PI * j / rays)};
  r[0] = {Eigen::Vector2d(std::cos(angle), std::sin(angle)), distance, true};
  return r;
}

}  // namespace

TEST_CASE("agents: repulsion is zero beyond the influence distance", "[agents][repulsion]") {
  const double angle = GENERATE(take(20, random(-M_PI, M_PI)));
  const double beyond = GENERATE(take(5, random(1.2001, 5.0)));
  const int rays = GENERATE(1, 8, 24);
  CHECK(repulsive_force(one_point(angle, beyond, rays), gains()).norm() == 0.0);
  // Missed rays count for nothing, however short their distance field.
  auto r = one_point(angle, 0.1, rays);
  r[0].hit = false;
  CHECK(repulsive_force(r, gains()).norm() == 0.0);
}

TEST_CASE("agents: repulsion points away from the sensed point", "[agents][repulsion]") {
  const double angle = GENERATE(take(30, random(-M_PI, M_PI)));
  const double d = GENERATE(take(5, random(0.05, 1.19)));
  const Eigen::Vector2d f = repulsive_force(one_point(angle, d, 16), gains());
  const Eigen::Vector2d to_point(std::cos(angle), std::sin(angle));
  REQUIRE(f.norm() > 0.0);
  CHECK_THAT(f.normalized().dot(-to_point), WithinAbs(1.0, 1e-12));
}

TEST_CASE("agents: repulsion grows as the distance shrinks", "[agents][repulsion]") {
  const double angle = GENERATE(take(20, random(-M_PI, M_PI)));
  const double far = GENERATE(take(5, random(0.1, 1.19)));
  const double near = far * GENERATE(take(3, random(0.2, 0.99)));
  const auto g = gains();
  CHECK(repulsive_force(one_point(angle, near, 16), g).norm() > repulsive_force(one_point(angle, far, 16), g).norm());
  // FIRAS by hand: eta (1/rho - 1/rho0) / rho^2, averaged over the 16 rays.
  CHECK_THAT(repulsive_force(one_point(angle, far, 16), g).norm(),
             WithinAbs(g.gain * (1 / far - 1 / g.influence) / (far * far) / 16, 1e-12));
}

TEST_CASE("agents: the cap bounds the repulsion and switching it off removes it", "[agents][repulsion]") {
  auto g = gains();
  g.max_force = 0.3;
  CHECK_THAT(repulsive_force(one_point(0.4, 0.01, 4), g).norm(), WithinAbs(0.3, 1e-12));
  // Avoidance off: the agent adds nothing, however near the point.
  AgentConfig c;
  c.avoidance = avoidance();
  c.avoidance.enabled = false;
  TransportAgent off(c), none(AgentConfig{});
  Measurement m;
  m.velocity = {0.05, 0.01};
  m.dt = 0.01;
  Measurement seen = m;
  seen.ranges = one_point(0.4, 0.01, 4);
  CHECK(off.act(seen) == none.act(m));
}

TEST_CASE("agents: an agent adds exactly the repulsion of its own readings", "[agents][repulsion]") {
  AgentConfig c;
  c.avoidance = avoidance();
  TransportAgent sensing(c), blind(c);
  Measurement m;
  m.velocity = {0.05, 0.01};
  m.dt = 0.01;
  Measurement seen = m;
  seen.ranges = one_point(1.0, 0.4, 12);
  const Eigen::Vector2d diff = sensing.act(seen) - blind.act(m);
  const Eigen::Vector2d expected = repulsive_force(seen.ranges, gains());
  CHECK_THAT(diff.x(), WithinAbs(expected.x(), 1e-15));
  CHECK_THAT(diff.y(), WithinAbs(expected.y(), 1e-15));
}

TEST_CASE("agents: windup freeze holds the integral and the estimates near obstacles", "[agents][repulsion]") {
  AgentConfig c;
  c.avoidance = avoidance();
  c.avoidance.windup = Windup::Freeze;
  TransportAgent a(c);
  Measurement m;
  m.velocity = {0.02, 0.03};
  m.dt = 0.01;
  m.ranges = one_point(0.0, 0.5, 8);
  a.act(m);
  a.act(m);  // integrates over the interval after a tick that saw the obstacle: held
  const Eigen::Vector2d held = a.error_integral();
  const Eigen::Vector4d theta = a.estimates();
  CHECK(held.norm() == 0.0);
  CHECK(theta.norm() == 0.0);
  CHECK(a.frozen());
  m.ranges = one_point(0.0, 2.0, 8);  // out of influence again
  a.act(m);                           // still the held interval
  a.act(m);
  CHECK(a.error_integral().norm() > 0.0);
  CHECK(a.estimates().norm() > 0.0);
}
