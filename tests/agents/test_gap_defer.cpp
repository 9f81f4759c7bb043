// The gap law's `defer` (agents/gap_law.h): which part of the corridor ahead a robot sees past
// the payload, worked by hand from its grasp; what a deferring robot tracks (its own choice
// and the team's translation, weighted), with the team's turn taken out through its compass;
// the cap at the task's speed and the start; a deferring robot's integrators held; the keys
// it needs.

#include <catch2/catch.hpp>
#include <cmath>

#include "agents/escape_law.h"
#include "agents/gap_law.h"

using namespace carry::agents;
using Catch::Matchers::WithinAbs;

namespace {

constexpr double kClearance = 0.15, kLength = 4.5;

Grasp grasp_at(const Eigen::Vector2d& offset, double angle = 0.0) {
  Grasp g;
  g.known = true;
  g.offset = offset;
  g.half_extents = {1.0, 0.5};
  g.angle = angle;
  return g;
}

Eigen::Vector2d turned(const Eigen::Vector2d& v, double a) {
  return {std::cos(a) * v.x() - std::sin(a) * v.y(), std::sin(a) * v.x() + std::cos(a) * v.y()};
}

GapLaw deferring(double defer = 0.8, double hold = 0.6, double restart = 0.0) {
  Params p(GapLaw::table());
  p.set("heading_hold", hold);
  p.set("defer", defer);
  p.set("lookahead", kLength);
  p.set("restart", restart);
  return GapLaw(p);
}

// A ring of 24 rays that hit nothing.
std::vector<RangeReading> empty_ring() {
  std::vector<RangeReading> r(24);
  for (int j = 0; j < 24; ++j) r[j].direction = {std::cos(2 * M_PI * j / 24), std::sin(2 * M_PI * j / 24)};
  return r;
}

}  // namespace

TEST_CASE("gap defer: the corridor a robot sees past the payload, by hand", "[agents][gap][defer]") {
  const Eigen::Vector2d ahead(1.0, 0.0);
  // The 2 m x 1 m box; the corridor ahead is 1.3 m wide (half width 0.5 + 0.15), sampled on
  // 5 lines across it. A front corner sees all of it.
  CHECK(GapLaw::corridor_visibility(ahead, grasp_at({1.0, 0.5}), kClearance, kLength) == 1.0);
  CHECK(GapLaw::corridor_visibility(ahead, grasp_at({1.0, -0.5}), kClearance, kLength) == 1.0);
  // From the middle of the left side only the line beyond its own side is seen: the sight line
  // to any point of the line at 0.325 m is 0.01 m below the side (inside the box) within 0.31 m
  // of the robot; 8 of the 40 points.
  CHECK_THAT(GapLaw::corridor_visibility(ahead, grasp_at({0.0, 0.5}), kClearance, kLength), WithinAbs(0.2, 1e-12));
  CHECK_THAT(GapLaw::corridor_visibility(ahead, grasp_at({-1.0, -0.5}), kClearance, kLength), WithinAbs(0.2, 1e-12));
  // Backing: the rear corner sees, the front corner is behind the box.
  CHECK(GapLaw::corridor_visibility(-ahead, grasp_at({-1.0, 0.5}), kClearance, kLength) == 1.0);
  CHECK_THAT(GapLaw::corridor_visibility(-ahead, grasp_at({1.0, 0.5}), kClearance, kLength), WithinAbs(0.2, 1e-12));
  // Sideways to the left: the whole left side sees, the right side sees nothing.
  const Eigen::Vector2d left(0.0, 1.0);
  CHECK(GapLaw::corridor_visibility(left, grasp_at({0.0, 0.5}), kClearance, kLength) == 1.0);
  CHECK(GapLaw::corridor_visibility(left, grasp_at({0.0, -0.5}), kClearance, kLength) == 0.0);
  // The same robot on a payload turned by 90 degrees, asked about the turned heading: the same.
  const double q = M_PI / 2;
  CHECK(GapLaw::corridor_visibility(turned(ahead, q), grasp_at(turned({1.0, 0.5}, q), q), kClearance, kLength) == 1.0);
  CHECK_THAT(GapLaw::corridor_visibility(turned(ahead, q), grasp_at(turned({0.0, 0.5}, q), q), kClearance, kLength),
             WithinAbs(0.2, 1e-12));
  // Without a grasp a robot cannot tell: it counts as seeing.
  CHECK(GapLaw::corridor_visibility(ahead, Grasp{}, kClearance, kLength) == 1.0);
}

TEST_CASE("gap defer: a grasp known roughly still puts the robot on the box's edge", "[agents][gap][defer]") {
  const Eigen::Vector2d ahead(1.0, 0.0);
  // A front corner whose arm it takes 5 % short on a box it takes 5 % large: as given, its
  // eye (0.95, 0.475) lies 0.1 m behind the box's front face (1.05) and 0.05 m inside its side
  // (0.525), and every sight line ahead would cross the box. On the ray through its arm the box's
  // edge is at (1.05, 0.525), its front corner: it sees the whole corridor.
  Grasp g = grasp_at({0.95, 0.475});
  g.half_extents = {1.05, 0.525};
  CHECK(GapLaw::corridor_visibility(ahead, g, kClearance, kLength) == 1.0);
  // Its arm taken 5 % long on a box taken 5 % small: the eye (1.05, 0.525) outside the box
  // (0.95, 0.475) comes back to the corner (0.95, 0.475): the same.
  g = grasp_at({1.05, 0.525});
  g.half_extents = {0.95, 0.475};
  CHECK(GapLaw::corridor_visibility(ahead, g, kClearance, kLength) == 1.0);
  // The middle of the left side taken 5 % inside: on its side, (0, 0.525), blind as the exact
  // one (0.2; the corridor is 0.025 m wider, its line beyond the side still the one seen).
  g = grasp_at({0.0, 0.475});
  g.half_extents = {1.05, 0.525};
  const Grasp exact = grasp_at({0.0, 0.5});
  CHECK_THAT(GapLaw::corridor_visibility(ahead, g, kClearance, kLength),
             WithinAbs(GapLaw::corridor_visibility(ahead, exact, kClearance, kLength), 1e-12));
}

TEST_CASE("gap defer: a blind robot tracks the team's translation, a seeing one its own choice", "[agents][gap][defer]") {
  const auto r = empty_ring();
  bool held = false;  // whether the last command held the robot's integrators and estimates
  // The team translates at V for 10 s without turning (the compass reads 0); the way home is
  // straight on (on the goal line), at v_des = 0.1.
  const auto target_after = [&](const Grasp& grasp, const Eigen::Vector2d& V, double defer, bool team_in_view = true) {
    GapLaw law = deferring(defer);
    AvoidanceInput in;
    in.readings = &r;
    in.grasp = &grasp;
    in.team_in_view = team_in_view;
    in.target_velocity = {0.1, 0.0};
    in.velocity = V;
    in.has_rotation = true;
    AvoidanceCommand c;
    for (int k = 0; k <= 1000; ++k) {  // the two 0.5 s low-passes have settled (e^-20)
      in.t = 0.01 * k;
      c = law.act(in);
    }
    REQUIRE(c.mode == GapLaw::Free);
    held = c.hold;
    return c.target_velocity;
  };
  const Grasp middle = grasp_at({0.0, 0.5}), front = grasp_at({1.0, 0.5});
  const Eigen::Vector2d V(0.07, 0.02);
  // The middle robot sees 0.2 of the corridor, under defer = 0.8: its own choice keeps the
  // least weight, 0.1: 0.1 (0.1, 0) + 0.9 (0.07, 0.02) = (0.073, 0.018).
  const Eigen::Vector2d t = target_after(middle, V, 0.8);
  CHECK_THAT(t.x(), WithinAbs(0.073, 1e-9));
  CHECK_THAT(t.y(), WithinAbs(0.018, 1e-9));
  CHECK(held);  // following the team, it does not learn from following it
  // A front corner sees it all: its own choice.
  const Eigen::Vector2d f = target_after(front, V, 0.8);
  CHECK_THAT(f.x(), WithinAbs(0.1, 1e-12));
  CHECK_THAT(f.y(), WithinAbs(0.0, 1e-12));
  CHECK_FALSE(held);
  // defer under what the middle robot sees (0.2 > 0.1): weight (0.2 - 0.1) / 0.9 = 1/9.
  const Eigen::Vector2d w = target_after(middle, V, 0.1);
  CHECK_THAT(w.x(), WithinAbs(0.1 / 9 + 0.07 * 8 / 9, 1e-9));
  // Never faster than the task: a team at 0.2 m/s is followed at 0.1 m/s, in its direction.
  const Eigen::Vector2d fast = target_after(middle, {0.2, 0.0}, 0.8);
  CHECK_THAT(fast.x(), WithinAbs(0.1, 1e-9));
  // A team that has not yet moved at half of v_des is not followed: the robot pushes as it chose.
  const Eigen::Vector2d slow = target_after(middle, {0.04, 0.0}, 0.8);
  CHECK_THAT(slow.x(), WithinAbs(0.1, 1e-12));
  CHECK_FALSE(held);
  // A ring that sees through the team (sensing.occlusion false) has nothing hidden from it:
  // the middle robot keeps its own choice.
  const Eigen::Vector2d through = target_after(middle, V, 0.8, false);
  CHECK_THAT(through.x(), WithinAbs(0.1, 1e-12));
  CHECK_THAT(through.y(), WithinAbs(0.0, 1e-12));
  CHECK_FALSE(held);
}

TEST_CASE("gap defer: restart, a team that has stood is not followed until it moves again", "[agents][gap][defer]") {
  // The middle robot (it sees 0.2 of the corridor) follows a team that went at 0.07 m/s for
  // 10 s; then the team stands for 20 s, then goes again.
  const auto r = empty_ring();
  const Grasp middle = grasp_at({0.0, 0.5});
  const auto run = [&](double restart, double* released_after, double* followed_again_after) {
    GapLaw law = deferring(0.8, 0.6, restart);
    AvoidanceInput in;
    in.readings = &r;
    in.grasp = &middle;
    in.target_velocity = {0.1, 0.0};
    in.has_rotation = true;
    AvoidanceCommand c;
    *released_after = *followed_again_after = -1.0;
    for (int k = 0; k <= 4000; ++k) {
      in.t = 0.01 * k;
      const bool standing = in.t > 10.0 && in.t <= 30.0;
      in.velocity = standing ? Eigen::Vector2d(0.0, 0.0) : Eigen::Vector2d(0.07, 0.0);
      c = law.act(in);
      if (standing && !c.hold && *released_after < 0.0) {
        *released_after = in.t - 10.0;
        CHECK(c.target_velocity == Eigen::Vector2d(0.1, 0.0));  // its own choice, in full
      }
      if (in.t > 30.0 && c.hold && *followed_again_after < 0.0) *followed_again_after = in.t - 30.0;
    }
    return c;
  };
  double released = 0.0, again = 0.0;
  SECTION("off: it follows the still team, its own choice at the least weight, held") {
    run(0.0, &released, &again);
    CHECK(released < 0.0);
  }
  SECTION("5 s: released 5 s after the followed translation fell under v_des / 10, followed again at v_des / 2") {
    const AvoidanceCommand c = run(5.0, &released, &again);
    // The two 0.5 s low-passes take 0.07 m/s under 0.01 m/s in t with (1 + 2t) e^(-2t) = 1/7,
    // t = 1.72 s (by hand); then 5 s.
    CHECK(released > 6.6);
    CHECK(released < 6.85);
    // Going again at 0.07 m/s, the low-passes reach 0.05 m/s in t with 1 - (1 + 2t) e^(-2t)
    // = 5/7, t = 1.22 s (by hand), and it follows (and holds) again.
    CHECK(again > 1.1);
    CHECK(again < 1.35);
    CHECK(c.hold);
    CHECK_THAT(c.target_velocity.x(), WithinAbs(0.1 * 0.1 + 0.9 * 0.07, 1e-6));
  }
}

TEST_CASE("gap defer: the team's turn, from the robot's compass, is not followed", "[agents][gap][defer]") {
  // The payload translates at V and turns at omega about its centre; the middle robot of the
  // left side moves with its point of that rigid motion and its compass reads the turn.
  const auto r = empty_ring();
  const Grasp grasp = grasp_at({0.0, 0.5});
  const Eigen::Vector2d V(0.06, 0.01);
  const double omega = 0.01, hold = 0.6;
  GapLaw law = deferring(0.8, hold);
  AvoidanceInput in;
  in.readings = &r;
  in.grasp = &grasp;
  in.target_velocity = {0.1, 0.0};
  in.has_rotation = true;
  AvoidanceCommand c;
  double theta = 0.0;
  Eigen::Vector2d arm = grasp.offset;
  for (int k = 0; k <= 1000; ++k) {
    in.t = 0.01 * k;
    theta = omega * in.t;
    arm = turned(grasp.offset, theta);
    in.rotation = theta;
    in.velocity = V + omega * Eigen::Vector2d(-arm.y(), arm.x());
    c = law.act(in);
  }
  // By hand: 0.1 of its own choice (straight on at 0.1; nothing sensed, on the line), 0.9 of
  // the translation V, plus the hold's own point velocity, -hold theta z x arm, at full weight.
  const Eigen::Vector2d expected = 0.1 * Eigen::Vector2d(0.1, 0.0) + 0.9 * V - hold * theta * Eigen::Vector2d(-arm.y(), arm.x());
  // The turn the robot's point has is omega |arm| = 5 mm/s; what is left of it after the two
  // low-passes' lag is omega^2 |arm| x 1 s = 0.05 mm/s.
  CHECK((c.target_velocity - expected).norm() < 2e-4);
  CHECK((c.target_velocity - expected - 0.9 * omega * Eigen::Vector2d(-arm.y(), arm.x())).norm() > 4e-3);
}

TEST_CASE("gap defer: the keys it needs", "[agents][gap][defer]") {
  // Without the compass's hold a deferring robot would follow the team's turn too.
  CHECK_THROWS_WITH(deferring(0.8, 0.0), Catch::Contains("defer needs heading_hold > 0"));
  CHECK_NOTHROW(deferring(0.0, 0.0));
  // The escape law does not take it (its legs would keep a backing team backing).
  CHECK(find_param(GapLaw::table(), "defer") != nullptr);
  CHECK(find_param(EscapeLaw::table(), "defer") == nullptr);
  CHECK(find_param(GapLaw::table(), "restart") != nullptr);  // acts only with defer
  Params restart_alone(GapLaw::table());
  restart_alone.set("restart", 15.0);
  CHECK_THROWS_WITH(GapLaw(restart_alone), Catch::Contains("restart needs defer > 0"));
  CHECK(find_param(EscapeLaw::table(), "restart") == nullptr);
  CHECK_NOTHROW(EscapeLaw(Params(EscapeLaw::table())));
}
