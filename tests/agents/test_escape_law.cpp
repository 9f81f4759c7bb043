// The escape law (agents/escape_law.h): its phases driven by hand, from a stall in front of
// a wall to rejoining the goal line, and the next escape going the other way.

#include <catch2/catch.hpp>

#include <cmath>

#include "agents/avoidance_law.h"
#include "agents/escape_law.h"

using namespace carry::agents;
using Catch::Matchers::WithinAbs;

namespace {

// 72 rays from the robot; hits on the wall x = wall (world frame = footprint frame) within 4 m.
std::vector<RangeReading> wall_scan(double robot_x, double wall) {
  std::vector<RangeReading> r(72);
  for (int j = 0; j < 72; ++j) {
    const double a = 2.0 * M_PI * j / 72;
    r[j].direction = {std::cos(a), std::sin(a)};
    const double d = r[j].direction.x() > 1e-9 ? (wall - robot_x) / r[j].direction.x() : INFINITY;
    r[j].hit = d <= 4.0;
    r[j].distance = r[j].hit ? d : 4.0;
  }
  return r;
}

struct Robot {
  EscapeLaw law;
  Grasp grasp;
  Eigen::Vector2d at = Eigen::Vector2d::Zero(), velocity = Eigen::Vector2d::Zero();
  double t = 0.0, line_offset = 0.0;
  AvoidanceCommand step(const std::vector<RangeReading>& scan) {
    AvoidanceInput in;
    in.readings = &scan;
    in.grasp = &grasp;
    in.target_velocity = {0.1, 0.0};  // the task: along +x at 0.1 m/s, the goal line y = 0
    in.velocity = velocity;
    in.line_offset = at.y();
    in.t = t;
    return law.act(in);
  }
};

Params escape_params() {
  Params p(EscapeLaw::table());
  p.set("stall_time", 5.0);
  p.set("back", 1.0);
  p.set("sweep", 3.0);
  p.set("pass", 2.0);
  return p;
}

}  // namespace

TEST_CASE("escape: a stalled robot backs off, goes sideways until the way ahead is free, and rejoins past the stall",
          "[agents][escape]") {
  Robot r{EscapeLaw(escape_params()), Grasp{}};
  r.grasp.known = true;
  r.grasp.offset = {1.0, 0.0};  // at the front edge of a 2 m x 1 m box
  r.grasp.half_extents = {1.0, 0.5};
  const double dt = 0.01;
  // A wall 0.3 m ahead of the robot across the whole scan: the gap law blocks, the robot stands.
  const auto blocked = wall_scan(0.0, 0.3);
  AvoidanceCommand c;
  int k = 0;
  for (; r.law.phase() == EscapeLaw::Track && k < 10000; ++k) {
    r.t = k * dt;
    c = r.step(blocked);
  }
  // Still from the start: the 1 s low-pass of the own speed is already under v_des / 5, so the
  // stall is declared after stall_time = 5 s.
  CHECK_THAT(r.t, WithinAbs(5.0, dt + 1e-9));
  REQUIRE(r.law.phase() == EscapeLaw::Backing);
  CHECK(r.law.escapes() == 1);
  CHECK(c.mode == EscapeLaw::Back);
  CHECK(c.target_velocity.x() < -0.09);  // straight back, nothing behind
  // The robot moves as it is told (its velocity is its command), the scan following it.
  const auto move = [&](int ticks, const std::function<std::vector<RangeReading>()>& scan) {
    for (int j = 0; j < ticks; ++j, ++k) {
      r.t = k * dt;
      c = r.step(scan());
      r.velocity = c.target_velocity;
      r.at += dt * r.velocity;
    }
  };
  const double wall_x = 0.3;
  while (r.law.phase() == EscapeLaw::Backing && k < 20000) move(1, [&] { return wall_scan(r.at.x(), wall_x); });
  // 1 m back by its own odometry (to within a tick at 0.1 m/s and the 20 deg/s turn of the leg's start).
  CHECK_THAT(r.at.x(), WithinAbs(-1.0, 0.02));
  REQUIRE(r.law.phase() == EscapeLaw::Sideways);
  // On the goal line: the first side is the right (-y). The wall still spans the scan: the leg
  // runs its full sweep (3 m) and then tracks the task again.
  move(1, [&] { return wall_scan(r.at.x(), wall_x); });
  CHECK(c.mode == EscapeLaw::Along);
  CHECK(c.target_velocity.y() < 0.0);
  while (r.law.phase() == EscapeLaw::Sideways && k < 40000) move(1, [&] { return wall_scan(r.at.x(), wall_x); });
  CHECK_THAT(r.at.y(), WithinAbs(-3.0, 0.05));
  CHECK(r.law.phase() == EscapeLaw::Track);
  // Stalled again (held still before the wall): the second escape goes left, 6 m.
  r.velocity.setZero();
  while (r.law.escapes() < 2 && k < 60000) {
    r.t = k++ * dt;
    c = r.step(wall_scan(r.at.x(), wall_x));
  }
  REQUIRE(r.law.phase() == EscapeLaw::Backing);
  while (r.law.phase() == EscapeLaw::Backing && k < 80000) move(1, [&] { return wall_scan(r.at.x(), wall_x); });
  // Now a wall that ends at y = 2: beyond it (footprint clear by the clearance) the way ahead is free.
  const auto wall_to_2 = [&] {
    auto s = wall_scan(r.at.x(), wall_x);
    for (auto& ray : s)
      if (ray.hit && r.at.y() + ray.distance * ray.direction.y() > 2.0) ray.hit = false, ray.distance = 4.0;
    return s;
  };
  const double y0 = r.at.y();
  while (r.law.phase() == EscapeLaw::Sideways && k < 120000) move(1, wall_to_2);
  REQUIRE(r.law.phase() == EscapeLaw::Passing);
  // Left, past the wall's end by the footprint's half width and the clearance (0.5 + 0.15).
  CHECK(r.at.y() > 2.0 + 0.5 + 0.15 - 0.05);
  CHECK(r.at.y() < 2.0 + 0.5 + 0.15 + 0.3);
  CHECK(r.at.y() - y0 < 6.0);
  // Passing: the way home held at the offset reached, the team goes straight on past the wall
  // and rejoins the line only 2 m beyond where it last stalled (x = -1, where the first
  // escape's back-off left it).
  const double held = r.at.y();
  while (r.law.phase() == EscapeLaw::Passing && k < 200000) move(1, wall_to_2);
  CHECK_THAT(r.at.y(), WithinAbs(held, 0.05));
  CHECK_THAT(r.at.x(), WithinAbs(-1.0 + 2.0, 0.02));
  CHECK(r.law.phase() == EscapeLaw::Track);
}

TEST_CASE("escape: its keys are the gap law's and its own", "[agents][escape]") {
  const auto names = avoidance_law_names();
  CHECK(std::find(names.begin(), names.end(), "escape") != names.end());
  for (const char* key : {"lookahead", "heading_hold", "stall_time", "back", "sweep", "pass"})
    CHECK(find_param(avoidance_law_table("escape"), key) != nullptr);
  Params bad = escape_params();
  bad.set("back", 0.0);
  CHECK_FALSE(check_param(*find_param(EscapeLaw::table(), "back"), bad.values("back")).empty());
}
