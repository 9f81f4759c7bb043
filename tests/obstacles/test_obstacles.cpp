// Obstacle geometry checks and the seeded generators.

#include <catch2/catch.hpp>

#include "obstacles/generators.h"
#include "obstacles/obstacle.h"
#include "obstacles/random.h"

using namespace carry::obstacles;

TEST_CASE("obstacles: degenerate shapes are rejected", "[obstacles][geometry]") {
  ObstacleDef p;
  p.shape = "polygon";
  p.points = {{0, 0}, {1, 0}};
  CHECK(geometry_error(p).find("at least 3") != std::string::npos);
  p.points = {{0, 0}, {1, 0}, {2, 0}};
  CHECK(geometry_error(p).find("collinear") != std::string::npos);
  p.points = {{0, 0}, {2, 0}, {1, 0.2}, {2, 2}, {0, 2}};
  CHECK(geometry_error(p).find("convex") != std::string::npos);
  p.points = {{0, 0}, {1, 0}, {0, 1}};
  CHECK(geometry_error(p).empty());
  ObstacleDef b;
  b.shape = "box";
  b.size = {0.5, -1.0};
  CHECK_FALSE(geometry_error(b).empty());
  ObstacleDef w;
  w.shape = "wall";
  w.points = {{1, 1}, {1, 1}};
  CHECK_FALSE(geometry_error(w).empty());
}

TEST_CASE("obstacles: clutter repeats for a seed and keeps out of the zones", "[obstacles][generators]") {
  ClutterDef d;
  d.count = 60;
  d.region_min = {0, -5};
  d.region_max = {20, 5};
  d.keep_out = {{{2, 0}, 2.0}, {{18, 0}, 1.5}};
  const auto a = random_clutter(d, 5), b = random_clutter(d, 5), c = random_clutter(d, 6);
  REQUIRE(a.size() == 60);
  CHECK(a.front().center == b.front().center);
  CHECK(a.back().center == b.back().center);
  CHECK(a.front().center != c.front().center);
  for (const auto& o : a) {
    // Nothing of the obstacle reaches into a zone: its farthest point from its centre
    // is its radius, or half a box's diagonal.
    const double reach = o.shape == "circle" ? o.radius : 0.5 * o.size.norm();
    for (const auto& k : d.keep_out) CHECK((o.center - k.center).norm() >= k.radius + reach - 1e-9);
  }
  d.keep_out = {{{10, 0}, 100.0}};
  CHECK_THROWS_AS(random_clutter(d, 5), std::invalid_argument);
}

TEST_CASE("obstacles: clutter draws each obstacle from its stream in one order (y, x, size, shape, angle)",
          "[obstacles][generators]") {
  // The draws are sequenced in the code, so that a seed is the same course whatever the
  // compiler (the language leaves the order of a call's arguments open).
  ClutterDef d;
  d.count = 1;
  d.region_min = {0, -5};
  d.region_max = {20, 5};
  Rng rng(substream(5, 0xC1u));
  const double uy = uniform01(rng), ux = uniform01(rng);
  const double size = uniform(rng, d.size_min, d.size_max);
  const bool box = uniform01(rng) < 0.5;
  const double angle = uniform(rng, 0.0, M_PI);
  const auto o = random_clutter(d, 5);
  REQUIRE(o.size() == 1);
  CHECK(o[0].center == d.region_min + Eigen::Vector2d(ux * 20.0, uy * 10.0));
  CHECK(o[0].shape == (box ? "box" : "circle"));
  if (box) {
    CHECK(o[0].size == Eigen::Vector2d(size, size));
    CHECK(o[0].angle == angle);
  } else {
    CHECK(o[0].radius == 0.5 * size);
  }
}

TEST_CASE("obstacles: corridor walls and slalom posts sit where they are asked", "[obstacles][generators]") {
  const auto walls = corridor({{0, 0}, {10, 0}, 3.0});
  REQUIRE(walls.size() == 2);
  CHECK(walls[0].points[0].y() == 1.5);
  CHECK(walls[1].points[0].y() == -1.5);
  const auto posts = slalom({{0, 0}, {10, 0}, 4, 0.8, 0.3});
  REQUIRE(posts.size() == 4);
  CHECK(posts[0].center.isApprox(Eigen::Vector2d(2, 0.8)));
  CHECK(posts[1].center.isApprox(Eigen::Vector2d(4, -0.8)));
}
