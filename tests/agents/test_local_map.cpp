// The map law's grid (agents/local_map.h): the footprint folded into it, worked out by hand
// cell by cell, and its A* against layouts whose only ways through are known.

#include <catch2/catch.hpp>

#include <cmath>

#include "agents/local_map.h"

using namespace carry::agents;

namespace {

// A 0.1 m grid over +-40 m, the footprint 1.0 m x 0.5 m half extents, at angle 0.
LocalMap grid() { return LocalMap(0.1, 40.0, {1.0, 0.5}, 0.0); }

// Hits every 0.05 m along the segment a-b.
void wall(LocalMap& m, const Eigen::Vector2d& a, const Eigen::Vector2d& b) {
  const int n = static_cast<int>(std::ceil((b - a).norm() / 0.05));
  for (int k = 0; k <= n; ++k) m.mark(a + (static_cast<double>(k) / n) * (b - a));
}

double length(const std::vector<Eigen::Vector2d>& path) {
  double s = 0.0;
  for (std::size_t k = 1; k < path.size(); ++k) s += (path[k] - path[k - 1]).norm();
  return s;
}

}  // namespace

TEST_CASE("local map: a hit marks the cells where the footprint's centre would cover it", "[agents][map]") {
  LocalMap m = grid();
  m.mark({3.02, 0.03});  // in the cell [3.0, 3.1) x [0.0, 0.1)
  CHECK(m.occupied({3.05, 0.05}));
  CHECK_FALSE(m.occupied({3.15, 0.05}));
  CHECK(m.occupied_cells() == 1);
  m.mark({3.07, 0.08});  // the same cell: counted once
  CHECK(m.occupied_cells() == 1);
  // Along x the footprint reaches 1.0 m: 1.0 / 0.1 + 0.5 rounds down to 10 cells each side of
  // the hit's, so centres in [2.0, 4.1) are blocked, and none beyond.
  CHECK(m.blocked({2.01, 0.05}));
  CHECK_FALSE(m.blocked({1.99, 0.05}));
  CHECK(m.blocked({4.09, 0.05}));
  CHECK_FALSE(m.blocked({4.11, 0.05}));
  // Across, 0.5 m: 5 cells each side, centres in [-0.5, 0.6).
  CHECK(m.blocked({3.0, 0.59}));
  CHECK_FALSE(m.blocked({3.0, 0.61}));
  CHECK(m.blocked({3.0, -0.49}));
  CHECK_FALSE(m.blocked({3.0, -0.51}));
  // A straight move along y = 2 passes it; one along y = 0 does not.
  CHECK(m.clear({0.0, 2.0}, {6.0, 2.0}));
  CHECK_FALSE(m.clear({0.0, 0.0}, {6.0, 0.0}));
}

TEST_CASE("local map: the grid's axes turn with the payload's starting angle", "[agents][map]") {
  // At 90 degrees the footprint's long side lies along y.
  LocalMap m(0.1, 40.0, {1.0, 0.5}, M_PI / 2);
  m.mark({0.02, 3.02});
  CHECK(m.blocked({0.02, 2.3}));   // 0.72 m away along the long side
  CHECK_FALSE(m.blocked({0.72, 3.02}));  // 0.7 m away across: beyond the 0.5 m side
}

TEST_CASE("local map: the plan goes through a wall's only opening wide enough", "[agents][map]") {
  LocalMap m = grid();
  // A wall across x = 5 from y = -6 to 6 with an opening 1.6 m wide at y in (-0.8, 0.8); the
  // footprint is 1.0 m wide: its centre may pass with |y| below 0.3 (less a cell's rounding).
  wall(m, {5.0, -6.0}, {5.0, -0.8});
  wall(m, {5.0, 0.8}, {5.0, 6.0});
  const auto path = m.plan({0.0, 3.0}, {0.0, 0.0}, {1.0, 0.0}, 10.0);
  REQUIRE(path.size() > 2);
  CHECK(path.back().x() >= 10.0 - 0.05);  // the goal: 10 m on along the line
  bool crossed = false;
  for (std::size_t k = 1; k < path.size(); ++k) {
    CHECK_FALSE(m.blocked(path[k]));  // never into a marked cell
    if (path[k - 1].x() < 5.0 && path[k].x() >= 5.0) {
      crossed = true;
      CHECK(std::abs(path[k].y()) < 0.35);
    }
  }
  CHECK(crossed);
  // No longer than the way through the opening and on by more than the cells' zigzag: from
  // (0, 3) to (5, 0.3) is 5.7 m, then 5 m on to x = 10, and the steps off the line cost more.
  CHECK(length(path) < 5.7 + 5.0 + 1.5);
}

TEST_CASE("local map: out of a trap's mouth and round it, on the side the cost prefers", "[agents][map]") {
  LocalMap m = grid();
  // A U open towards -x: its back at x = 6, its sides at y = +-2 from x = 2 to 6. The centre
  // starts inside at (4, 0); round the U it must first get its footprint (1 m half length)
  // out past x = 2, its centre below x = 1.
  wall(m, {6.0, -2.0}, {6.0, 2.0});
  wall(m, {2.0, 2.0}, {6.0, 2.0});
  wall(m, {2.0, -2.0}, {6.0, -2.0});
  for (const double side : {0.1, -0.1}) {
    const auto path = m.plan({4.0, 0.0}, {0.0, 0.0}, {1.0, 0.0}, 8.0, side);
    REQUIRE(path.size() > 2);
    double min_x = INFINITY, min_y = INFINITY, max_y = -INFINITY;
    for (const auto& p : path) {
      min_x = std::min(min_x, p.x());
      min_y = std::min(min_y, p.y());
      max_y = std::max(max_y, p.y());
    }
    CHECK(min_x < 1.05);
    CHECK(path.back().x() >= 12.0 - 0.05);
    if (side > 0) {  // the left dearer: round the right, its centre half a metre below y = -2
      CHECK(min_y < -2.45);
      CHECK(max_y < 0.5);
    } else {
      CHECK(max_y > 2.45);
      CHECK(min_y > -0.5);
    }
  }
}

TEST_CASE("local map: a plan that starts within the margin of a hit leaves it, and none when walled in", "[agents][map]") {
  LocalMap m = grid();
  m.mark({0.5, 0.0});  // half a metre ahead of the centre: inside the footprint's reach
  REQUIRE(m.blocked({0.0, 0.0}));
  const auto path = m.plan({0.0, 0.0}, {0.0, 0.0}, {1.0, 0.0}, 5.0);
  REQUIRE(path.size() > 2);
  CHECK(path.back().x() >= 5.0 - 0.05);
  CHECK_FALSE(m.blocked(path.back()));
  // A closed box round the centre: nowhere to go.
  LocalMap boxed = grid();
  wall(boxed, {-3.0, -3.0}, {3.0, -3.0});
  wall(boxed, {3.0, -3.0}, {3.0, 3.0});
  wall(boxed, {3.0, 3.0}, {-3.0, 3.0});
  wall(boxed, {-3.0, 3.0}, {-3.0, -3.0});
  CHECK(boxed.plan({0.0, 0.0}, {0.0, 0.0}, {1.0, 0.0}, 5.0).empty());
}

TEST_CASE("local map: a ray sees the cells it passed, not the one it ended in", "[agents][map]") {
  LocalMap m = grid();
  CHECK_FALSE(m.seen({1.0, 0.05}));
  m.see({0.0, 0.05}, {2.0, 0.05});
  CHECK(m.seen({0.05, 0.05}));
  CHECK(m.seen({1.0, 0.05}));
  CHECK(m.seen({1.95, 0.05}));
  CHECK_FALSE(m.seen({2.05, 0.05}));
  CHECK_FALSE(m.seen({1.0, 0.25}));
}
