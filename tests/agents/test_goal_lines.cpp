// Goal-line following from the robot's own odometry.

#include <catch2/catch.hpp>

#include "agents/transport_agent.h"

using namespace carry::agents;
using Catch::Matchers::WithinAbs;

TEST_CASE("agents: a robot turns onto the next goal line when its odometry reaches the corner", "[agents][route]") {
  AgentConfig c;
  c.gains.law = "pi";
  c.gains.params.set("k_i", 0.0);
  c.task.route = {{Eigen::Vector2d::UnitX(), 1.0}, {Eigen::Vector2d::UnitY(), 0.5}};
  TransportAgent a(c);
  Measurement m;
  m.dt = 0.01;
  m.velocity = {0.1, 0.0};
  // At 0.1 m/s along x the odometry reaches 1.0 m after 10 s (1000 ticks of 10 ms).
  for (int k = 0; k <= 999; ++k) {
    const Eigen::Vector2d u = a.act(m);
    REQUIRE(a.segment() == 0);
    REQUIRE_THAT(u.x(), WithinAbs(0.0, 1e-12));  // moving at v_des along the first line
  }
  Eigen::Vector2d u = a.act(m);
  CHECK(a.segment() == 1);
  CHECK_THAT(a.odometry().x(), WithinAbs(1.0, 1e-9));
  // Now the target is 0.1 m/s along y: -k s = -0.2 ((0.1, 0) - (0, 0.1)).
  CHECK_THAT(u.x(), WithinAbs(-0.02, 1e-12));
  CHECK_THAT(u.y(), WithinAbs(0.02, 1e-12));
  // Progress along the second line counts from the planned corner: the first tick
  // at the new velocity adds 0.5 mm (trapezoid), each further one 1 mm, so the
  // 0.5 m line ends at the 501st.
  m.velocity = {0.0, 0.1};
  for (int k = 0; k < 500; ++k) a.act(m);
  CHECK(a.segment() == 1);
  u = a.act(m);
  CHECK(a.segment() == 2);  // past the last line: stop
  CHECK_THAT(u.y(), WithinAbs(-0.02, 1e-12));
}

TEST_CASE("agents: the corner integral is carried or reset on request", "[agents][route]") {
  for (CornerIntegral mode : {CornerIntegral::Carry, CornerIntegral::Reset}) {
    AgentConfig c;
    c.gains.law = "pi";
    c.task.route = {{Eigen::Vector2d::UnitX(), 0.05}, {Eigen::Vector2d::UnitY(), 10.0}};
    c.task.corner = mode;
    TransportAgent a(c);
    Measurement m;
    m.dt = 0.01;
    m.velocity = {0.05, 0.02};  // slow and off the line: the integral grows
    double before = 0.0;
    for (int k = 0; k < 1000 && a.segment() == 0; ++k) {
      before = a.error_integral().norm();
      a.act(m);
    }
    REQUIRE(a.segment() == 1);
    REQUIRE(before > 0.0);
    if (mode == CornerIntegral::Carry)
      CHECK(a.error_integral().norm() > 0.9 * before);
    else
      CHECK(a.error_integral().norm() < 0.02 * before);
  }
}
