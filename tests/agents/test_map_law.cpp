// The map law (agents/map_law.h) driven by hand: the gap law itself until the team stands,
// then a robot that came into a U plans its way back out of the mouth and leads by as much as
// it has seen of it, and one that has not seen that way follows the team.

#include <catch2/catch.hpp>

#include <algorithm>
#include <cmath>

#include "agents/avoidance_law.h"
#include "agents/gap_law.h"
#include "agents/map_law.h"

using namespace carry::agents;

namespace {

struct Segment {
  Eigen::Vector2d a, b;
};

// A U open towards -x: its back at x = 6, its sides at y = +-2 from x = 2 to 6.
const std::vector<Segment> kTrap = {{{6.0, -2.0}, {6.0, 2.0}}, {{2.0, 2.0}, {6.0, 2.0}}, {{2.0, -2.0}, {6.0, -2.0}}};

// 72 rays over 4 m from `robot`, hits on the segments; a robot at the payload's front-left
// corner does not see through the payload behind it to its right (those rays end 5 cm out,
// as the self filter leaves a ray that meets the team).
std::vector<RangeReading> scan(const Eigen::Vector2d& robot, const std::vector<Segment>& walls) {
  std::vector<RangeReading> r(72);
  for (int j = 0; j < 72; ++j) {
    const double a = 2.0 * M_PI * j / 72;
    const Eigen::Vector2d u(std::cos(a), std::sin(a));
    r[j].direction = u;
    r[j].distance = 4.0;
    if (u.x() < -1e-9 && u.y() < -1e-9) {
      r[j].distance = 0.05;
      continue;
    }
    for (const Segment& s : walls) {
      // robot + t u = a + w (b - a), t in (0, 4], w in [0, 1]
      const Eigen::Vector2d e = s.b - s.a, g = s.a - robot;
      const double det = e.x() * u.y() - e.y() * u.x();
      if (std::abs(det) < 1e-12) continue;
      const double t = (e.x() * g.y() - e.y() * g.x()) / det, w = (u.x() * g.y() - u.y() * g.x()) / det;
      if (t > 0.0 && t <= r[j].distance && w >= 0.0 && w <= 1.0) r[j].distance = t, r[j].hit = true;
    }
  }
  return r;
}

Params map_params() {
  Params p(MapLaw::table());
  p.set("lookahead", 4.5);
  p.set("heading_hold", 0.6);
  p.set("defer", 0.8);
  return p;
}

struct Robot {
  Grasp grasp;
  double t = 0.0;
  AvoidanceCommand step(AvoidanceLaw& law, const Eigen::Vector2d& centre, const Eigen::Vector2d& velocity,
                        const std::vector<RangeReading>& readings) {
    AvoidanceInput in;
    in.readings = &readings;
    in.grasp = &grasp;
    in.target_velocity = {0.1, 0.0};  // the task: along +x at 0.1 m/s, the goal line y = 0
    in.velocity = velocity;
    in.line_offset = centre.y();
    in.has_rotation = true;  // its compass: the payload has not turned
    in.t = t;
    return law.act(in);
  }
};

Robot front_left() {
  Robot r;
  r.grasp.known = true;
  r.grasp.offset = {1.0, 0.45};  // the front-left corner of a 2 m x 0.9 m payload
  r.grasp.half_extents = {1.0, 0.45};
  return r;
}

}  // namespace

TEST_CASE("map: its keys are the gap law's and its own", "[agents][map]") {
  for (const char* key : {"lookahead", "defer", "agree", "cell", "margin", "horizon", "replan", "pursuit", "stand"})
    CHECK(find_param(MapLaw::table(), key) != nullptr);
  Params bad = map_params();
  bad.set("cell", 0.0);
  CHECK_FALSE(check_param(*find_param(MapLaw::table(), "cell"), bad.values("cell")).empty());
  const auto names = avoidance_law_names();
  CHECK(std::find(names.begin(), names.end(), "map") != names.end());
}

TEST_CASE("map: until the team stands it is the gap law with the same keys", "[agents][map]") {
  Params p = map_params();
  MapLaw map(p);
  GapLaw gap(p);  // MapLaw's extra keys are not the gap law's business
  Robot r = front_left();
  // The team drives into the U at v_des: both laws see the same scans, command alike.
  for (int k = 0; k <= 800; ++k) {
    r.t = 0.05 * k;
    const Eigen::Vector2d centre(0.005 * k, 0.0);
    const auto readings = scan(centre + r.grasp.offset, kTrap);
    const AvoidanceCommand a = r.step(map, centre, {0.1, 0.0}, readings), b = r.step(gap, centre, {0.1, 0.0}, readings);
    REQUIRE(a.target_velocity == b.target_velocity);
    REQUIRE(a.mode == b.mode);
    REQUIRE(a.hold == b.hold);
  }
  CHECK_FALSE(map.planned());
  CHECK(map.map()->occupied_cells() > 50);  // the U's walls remembered on the way in
}

TEST_CASE("map: a robot that came into a U plans back out of its mouth once the team stands, and leads",
          "[agents][map]") {
  MapLaw law(map_params());
  Robot r = front_left();
  const double dt = 0.05;
  // In along the line, the centre from x = 0 to 4 (the front 1 m short of the U's back), its
  // ring seeing the U and the floor it passes.
  for (int k = 0; k <= 800; ++k) {
    r.t = dt * k;
    const Eigen::Vector2d centre(0.1 * dt * k, 0.0);
    r.step(law, centre, {0.1, 0.0}, scan(centre + r.grasp.offset, kTrap));
  }
  REQUIRE_FALSE(law.planned());
  // Then the team stands. After `stand` (3 s) of its own velocity under v_des / 10 (the 1 s
  // low-pass falls there within 2.3 s) the robot plans.
  const Eigen::Vector2d centre(4.0, 0.0);
  const auto still = scan(centre + r.grasp.offset, kTrap);
  AvoidanceCommand c;
  const double stood = r.t;
  while (!law.planned() && r.t < stood + 10.0) {
    r.t += dt;
    c = r.step(law, centre, {0.0, 0.0}, still);
  }
  REQUIRE(law.planned());
  CHECK(law.escaping());
  CHECK(r.t - stood > 3.0);
  CHECK(r.t - stood < 3.0 + 2.3 + 1.0 + dt);  // + a replan period at most
  CHECK_THAT(law.centre().x(), Catch::Matchers::WithinAbs(4.0, 0.02));
  // The way out is back along the way in (the ties go to the right of the line).
  CHECK(law.steer().x() < -0.7);
  CHECK(law.steer().y() <= 0.05);
  // It saw that floor on the way in, ahead of the payload, all but the floor the payload stood
  // on at the start (behind this front robot from the first scan on): of the footprint's
  // sampled points along the path's first 3 m (60 outside the payload now), those with x < 1
  // off the payload's top side, about 8.
  CHECK(law.sight() > 0.8);
  CHECK(law.sight() < 0.95);
  CHECK(c.mode == MapLaw::Planned);
  // The gap law turns its heading at 20 deg/s towards the plan's: ten seconds on it points
  // back, and defer weighs its own choice by (sight - 0.8) / 0.2 against the team's motion
  // (none: the team stands), so it leads by that much, and holds its integrators for the rest.
  for (int j = 0; j < 200; ++j) {
    r.t += dt;
    c = r.step(law, centre, {0.0, 0.0}, still);
  }
  const double weight = (law.sight() - 0.8) / 0.2;
  CHECK(c.target_velocity.x() < 0.0);
  CHECK_THAT(c.target_velocity.norm(), Catch::Matchers::WithinAbs(0.1 * weight, 0.005));
  CHECK(c.hold);
}

TEST_CASE("map: a robot that has not seen the way out defers to the team's motion", "[agents][map]") {
  // The same stand, but the robot arrives knowing nothing behind it: only the still scan.
  MapLaw law(map_params());
  Robot r = front_left();
  const Eigen::Vector2d centre(4.0, 0.0);
  const auto still = scan(centre + r.grasp.offset, kTrap);
  AvoidanceCommand c;
  // The team's last half metre in (defer follows only a team that has moved), from x = 3.5.
  for (int k = 0; k <= 100; ++k) {
    r.t = 0.05 * k;
    const Eigen::Vector2d at(3.5 + 0.005 * k, 0.0);
    c = r.step(law, at - Eigen::Vector2d(3.5, 0.0), {0.1, 0.0}, scan(at + r.grasp.offset, kTrap));
  }
  for (int k = 0; k < 400 && !law.planned(); ++k) {
    r.t += 0.05;
    c = r.step(law, centre, {0.0, 0.0}, still);
  }
  REQUIRE(law.planned());
  CHECK(law.steer().x() < 0.0);
  CHECK(law.sight() < 0.5);  // behind the payload: never seen
  for (int j = 0; j < 40; ++j) {
    r.t += 0.05;
    c = r.step(law, centre, {0.0, 0.0}, still);
  }
  CHECK(c.hold);  // deferring: its integrators held, its command mostly the team's (still) motion
  CHECK(c.target_velocity.norm() < 0.05);
}

TEST_CASE("map: a team sliding along a wall plans once it has gained too little along the line (progress)",
          "[agents][map]") {
  // A wall across the line at x = 2.6 from y = -2.5 to 8: the team comes along the line at
  // v_des, its front robot 0.3 m short of the wall, then slides up along it at v_des / 2 (never
  // under v_des / 10: the team does not stand, and `stand` never fires).
  const std::vector<Segment> wall = {{{2.6, -2.5}, {2.6, 8.0}}};
  const double dt = 0.05, in_for = 13.0;
  auto run = [&](double progress, double slide_for, double* planned_after, double* escaping_after = nullptr) {
    Params p = map_params();
    p.set("progress", progress);
    MapLaw law(p);
    Robot r = front_left();
    Eigen::Vector2d centre(0.0, 0.0);
    for (int k = 0; r.t < in_for + slide_for; ++k) {
      r.t = dt * k;
      const bool sliding = r.t > in_for;
      const Eigen::Vector2d v = sliding ? Eigen::Vector2d(0.0, 0.05) : Eigen::Vector2d(0.1, 0.0);
      if (k > 0) centre += dt * v;
      r.step(law, centre, v, scan(centre + r.grasp.offset, wall));
      if (law.planned() && *planned_after < 0.0) *planned_after = r.t - in_for;
      if (escaping_after && law.escaping() && *escaping_after < -1e8) *escaping_after = r.t - in_for;
    }
    return law;
  };
  SECTION("off: the gap law slides on") {
    double after = -1.0;
    const MapLaw law = run(0.0, 30.0, &after);
    CHECK(after < 0.0);
    CHECK_FALSE(law.escaping());
  }
  SECTION("progress 10 s: it plans once the last 10 s gained under 0.25 m, 7.5-8 s into the slide") {
    double after = -1.0;
    const MapLaw law = run(10.0, 12.0, &after);
    // The window's gain, 0.1 m/s x (10 s - time sliding), is a quarter of v_des x 10 s at 7.5 s
    // and under it from the next sample (every 0.5 s) on.
    CHECK(after > 7.5);
    CHECK(after < 8.0 + dt);
    CHECK(law.escaping());
    REQUIRE(law.planned());
    // Round the wall's near end, back down past the line, not on up along it.
    CHECK(law.steer().y() < -0.3);
  }
  SECTION("progress 0.2 s, under one sample interval: the window still spans 0.5 s") {
    // The window holds two samples 0.5 s apart, so the centre is compared with where it was
    // 0.5-1 s before, never with itself: on the way in it gains 0.05-0.1 m there against a
    // threshold of 0.25 x 0.1 m/s x 0.2 s = 5 mm, and the law does not escape; sliding it gains
    // nothing along the line, and it does once both samples are of the slide (by hand, within
    // 1 s of its start).
    double planned = -1.0, escaped = -1e9;
    run(0.2, 3.0, &planned, &escaped);
    CHECK(escaped >= 0.0);
    CHECK(escaped < 1.0 + dt);
  }
}
