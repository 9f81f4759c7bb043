// The trap and passage generators against their definitions, measured on the walls they
// make: a U's mouth and depth within their ranges and open towards the line's start, an L
// of two walls, a passage's opening within its range and off the line by at most `offset`,
// each seed its own course and the same seed the same one; and their keys in a course file.

#include <catch2/catch.hpp>

#include <cmath>

#include "obstacles/generators.h"
#include "sandbox/model/input_error.h"
#include "test_support.h"

using namespace carry::obstacles;

TEST_CASE("obstacles: traps are U and L walls across the line, open towards its start, as drawn", "[obstacles][traps]") {
  TrapDef d;
  d.from = {0, 0};
  d.to = {20, 0};
  d.count = 3;
  d.width_min = 2.0, d.width_max = 3.0, d.depth_min = 1.5, d.depth_max = 5.0, d.offset = 0.6;
  int us = 0, ls = 0;
  for (std::uint64_t seed = 1; seed <= 50; ++seed) {
    const auto out = traps(d, seed);
    REQUIRE(out.size() == 3);
    CHECK(traps(d, seed).front().points == out.front().points);  // the same seed, the same course
    CHECK(traps(d, seed + 1000).front().points != out.front().points);
    for (const auto& o : out) {
      CHECK(o.shape == "polyline");
      const auto& p = o.points;
      REQUIRE((p.size() == 4 || p.size() == 3));
      // Along the line (x) the walls go from the mouth at p[0] to the far wall; across it (y)
      // the mouth's width.
      const double depth = p[1].x() - p[0].x();
      CHECK(depth >= d.depth_min - 1e-12);
      CHECK(depth <= d.depth_max + 1e-12);
      CHECK(p[0].x() >= 0.1 * 20 - 1e-12);
      CHECK(p[1].x() <= 0.9 * 20 + 1e-12);
      if (p.size() == 4) {  // U: mouth p[0]..p[3], far wall p[1]..p[2]
        ++us;
        const double width = std::abs(p[3].y() - p[0].y());
        CHECK(width >= d.width_min - 1e-12);
        CHECK(width <= d.width_max + 1e-12);
        CHECK(std::abs(0.5 * (p[0].y() + p[3].y())) <= d.offset + 1e-12);
        CHECK(p[3].x() == Approx(p[0].x()));  // the open side faces the start
      } else {  // L: one side wall and the far wall
        ++ls;
        const double width = std::abs(p[2].y() - p[1].y());
        CHECK(width >= d.width_min - 1e-12);
        CHECK(width <= d.width_max + 1e-12);
        CHECK(p[2].x() == Approx(p[1].x()));  // the far wall across the line
      }
    }
  }
  CHECK(us > 30);  // both kinds drawn, about evenly
  CHECK(ls > 30);
}

TEST_CASE("obstacles: a passage is a wall across the line with one opening in its range, near the line",
          "[obstacles][passages]") {
  PassageDef d;
  d.from = {0, 0};
  d.to = {0, 12};  // along +y: the walls run along x
  d.walls = 2;
  d.opening_min = 1.3, d.opening_max = 2.0, d.offset = 0.4, d.span = 4.0;
  for (std::uint64_t seed = 1; seed <= 50; ++seed) {
    const auto out = passages(d, seed);
    REQUIRE(out.size() == 4);
    for (int k = 0; k < 2; ++k) {
      const auto &a = out[2 * k], &b = out[2 * k + 1];
      CHECK(a.shape == "wall");
      const double y = 12.0 * (k + 1) / 3.0;  // evenly spaced between the ends
      for (const auto& p : {a.points[0], a.points[1], b.points[0], b.points[1]}) CHECK(p.y() == Approx(y));
      // a runs from -span to the opening's near edge, b from its far edge to +span (x = -side).
      const double lo = -a.points[1].x(), hi = -b.points[0].x();
      CHECK(-a.points[0].x() == Approx(-4.0));
      CHECK(-b.points[1].x() == Approx(4.0));
      CHECK(hi - lo >= d.opening_min - 1e-12);
      CHECK(hi - lo <= d.opening_max + 1e-12);
      CHECK(std::abs(0.5 * (lo + hi)) <= d.offset + 1e-12);
    }
  }
  d.span = 1.0;  // the opening would not fit
  CHECK_THROWS_AS(passages(d, 1), std::invalid_argument);
}

TEST_CASE("obstacles: trap and passage generators in a course file, and their bad keys located", "[obstacles][traps]") {
  const auto s = carry::test::scenario_from(
      "course:\n  generators:\n"
      "    - {type: trap, from: [3, 0], to: [20, 0], count: 2, width: [2, 3], depth: [2, 5], kinds: [u]}\n"
      "    - {type: passage, from: [3, 0], to: [20, 0], walls: 1, opening: [2.6, 4], span: 6}\n");
  REQUIRE(s.course.obstacles.size() == 4);
  CHECK(s.course.obstacles[0].points.size() == 4);  // kinds: [u]
  CHECK(s.course.obstacles[2].shape == "wall");
  const auto fails = [](const std::string& yaml) {
    try {
      carry::test::scenario_from(yaml);
    } catch (const carry::sandbox::InputError& e) {
      return std::string(e.what());
    }
    return std::string("accepted");
  };
  CHECK(fails("course: {generators: [{type: trap, width: [3, 2]}]}\n").find("width") != std::string::npos);
  CHECK(fails("course: {generators: [{type: trap, kinds: [v]}]}\n").find("u and/or l") != std::string::npos);
  CHECK(fails("course: {generators: [{type: passage, opening: [1, 3], span: 1}]}\n").find("span") != std::string::npos);
}
