// The team silhouette (agents/team_silhouette.h) by hand: a ring whose rays 0-2 meet the
// payload at known distances, learnt through noise, then a scan with an obstacle.

#include <catch2/catch.hpp>

#include <cmath>
#include <random>

#include "agents/team_silhouette.h"

using carry::agents::Grasp;
using carry::agents::RangeReading;
using carry::agents::TeamSilhouette;

namespace {

// A robot 0.5 m left of a 1 m x 1 m footprint's centre, on its left side.
Grasp grasp() {
  Grasp g;
  g.known = true;
  g.offset = {-0.5, 0.0};
  g.half_extents = {0.5, 0.5};
  return g;
}

// Eight rays, 45 deg apart from +x: rays 7, 0 and 1 look into the footprint (the payload at
// 0.01 m straight ahead, 0.71 m at 45 deg where they meet its far corners' sides), the
// others out: ray 4 hits an obstacle 2 m away, the rest nothing.
std::vector<RangeReading> scan(double noise, std::mt19937& rng) {
  std::normal_distribution<double> n(0.0, noise);
  std::vector<RangeReading> r(8);
  for (int j = 0; j < 8; ++j) r[j].direction = {std::cos(j * M_PI / 4), std::sin(j * M_PI / 4)};
  r[0] = {r[0].direction, 0.01 + n(rng), true};
  r[1] = {r[1].direction, 0.7071 + n(rng), true};
  r[7] = {r[7].direction, 0.7071 + n(rng), true};
  r[4] = {r[4].direction, 2.0 + n(rng), true};
  return r;
}

}  // namespace

TEST_CASE("team silhouette: learns the rays that meet the team and drops only their hits", "[agents][silhouette]") {
  std::mt19937 rng(7);
  const double noise = 0.01;
  TeamSilhouette s(0.03 + 5 * noise);
  for (int k = 0; k < TeamSilhouette::kLearnScans; ++k) {
    REQUIRE_FALSE(s.learnt());
    const auto sc = scan(noise, rng);
    s.learn(sc, grasp(), 0.0);
  }
  REQUIRE(s.learnt());
  CHECK(s.team_distance(0) == Approx(0.01).margin(3 * noise / std::sqrt(20.0)));
  CHECK(s.team_distance(1) == Approx(0.7071).margin(3 * noise / std::sqrt(20.0)));
  CHECK(s.team_distance(7) == Approx(0.7071).margin(3 * noise / std::sqrt(20.0)));
  for (int j : {2, 3, 4, 5, 6}) CHECK(s.team_distance(j) < 0.0);

  SECTION("a thousand noisy scans of the team alone: never a team hit left") {
    int left = 0, kept = 0;
    for (int k = 0; k < 1000; ++k) {
      const auto& out = s.without_team(scan(noise, rng), grasp(), 0.0);
      left += out[0].hit + out[1].hit + out[7].hit;
      kept += out[4].hit;
    }
    CHECK(left == 0);
    CHECK(kept == 1000);  // the obstacle of ray 4, outside the footprint, always stays
  }
  SECTION("an obstacle between the robot and a far part of its team is kept") {
    auto sc = scan(0.0, rng);
    sc[1].distance = 0.4;  // nearer than the team's 0.71 m by more than the tolerance
    CHECK(s.without_team(sc, grasp(), 0.0)[1].hit);
    sc[1].distance = 0.7071 - 0.07;  // within it: the team
    CHECK_FALSE(s.without_team(sc, grasp(), 0.0)[1].hit);
  }
  SECTION("the learnt rays do not depend on the grasp any more: a wrong one after learning changes nothing") {
    Grasp wrong = grasp();
    wrong.half_extents *= 0.5;
    const auto& out = s.without_team(scan(noise, rng), wrong, 0.3);
    CHECK_FALSE(out[0].hit);
    CHECK_FALSE(out[1].hit);
    CHECK(out[4].hit);
  }
  SECTION("another ring size starts the learning again") {
    std::vector<RangeReading> four(4);
    s.learn(four, grasp(), 0.0);
    CHECK_FALSE(s.learnt());
  }
}

TEST_CASE("team silhouette: while learning, the footprint grown by kReach is the team", "[agents][silhouette]") {
  std::mt19937 rng(3);
  TeamSilhouette s;
  auto sc = scan(0.0, rng);
  const auto& out = s.without_team(sc, grasp(), 0.0);
  CHECK_FALSE(out[0].hit);
  CHECK_FALSE(out[1].hit);
  CHECK(out[4].hit);
  // A point kReach - 1 cm beyond the footprint's left side is the team; 1 cm beyond kReach it is not.
  sc[4].distance = TeamSilhouette::kReach - 0.01;
  CHECK_FALSE(s.without_team(sc, grasp(), 0.0)[4].hit);
  sc[4].distance = TeamSilhouette::kReach + 0.01;
  CHECK(s.without_team(sc, grasp(), 0.0)[4].hit);
}
