// Every registered shape through one harness (as the law registry's harness runs every law):
// its example is valid, its outline lies within its bounds, its inside test agrees with its
// Box2D fixtures on random points, and it survives a scenario file's write and read.

#include <catch2/catch.hpp>
#include <random>

#include "obstacles/obstacle.h"
#include "obstacles/shape.h"
#include "sandbox/model/scenario_loader.h"
#include "sandbox/model/scenario_writer.h"
#include "test_support.h"

using namespace carry::obstacles;

TEST_CASE("obstacles: every shape's traits agree with one another and with Box2D", "[obstacles][shapes]") {
  const auto names = shape_names();
  REQUIRE(names.size() >= 6);  // box, capsule, circle, polygon, polyline, wall
  std::mt19937 rng(7);
  for (const auto& name : names) {
    INFO("shape " << name);
    const ShapeTraits& t = shape_traits(name);
    REQUIRE(t.check);
    REQUIRE(t.fixtures);
    REQUIRE(t.outline);
    REQUIRE(t.contains);
    REQUIRE(t.example);
    const ObstacleDef o = t.example();
    CHECK(o.shape == name);
    CHECK(geometry_error(o).empty());
    Eigen::Vector2d lo, hi;
    bounds(o, lo, hi);
    for (const auto& p : outline(o, 64)) {
      CHECK((p.array() >= lo.array() - 1e-12).all());
      CHECK((p.array() <= hi.array() + 1e-12).all());
    }
    const auto fixtures = t.fixtures(o);
    REQUIRE(!fixtures.empty());
    b2Transform identity;
    identity.SetIdentity();
    std::uniform_real_distribution<double> ux(lo.x() - 0.2, hi.x() + 0.2), uy(lo.y() - 0.2, hi.y() + 0.2);
    int inside = 0;
    for (int k = 0; k < 2000; ++k) {
      const Eigen::Vector2d p(ux(rng), uy(rng));
      bool in_box2d = false;
      for (const auto& f : fixtures) in_box2d = in_box2d || f->TestPoint(identity, to_b2(p));
      // Box2D's polygons carry a skin and work in float: points within 1 cm of the boundary may differ.
      bool near = false;
      for (const Eigen::Vector2d& d : {Eigen::Vector2d(0.01, 0), Eigen::Vector2d(-0.01, 0), Eigen::Vector2d(0, 0.01),
                                      Eigen::Vector2d(0, -0.01)})
        near = near || contains(o, p + d) != contains(o, p);
      if (!near) CHECK(contains(o, p) == (t.closed && in_box2d));
      if (!t.closed) CHECK_FALSE(contains(o, p));
      if (!p.array().isFinite().all() || p.x() < lo.x() || p.y() < lo.y() || p.x() > hi.x() || p.y() > hi.y())
        CHECK_FALSE(contains(o, p));  // nothing inside beyond the bounds
      inside += contains(o, p) ? 1 : 0;
    }
    if (t.closed) CHECK(inside > 100);
  }
}

TEST_CASE("obstacles: every shape survives a scenario file's write and read", "[obstacles][shapes]") {
  using namespace carry::sandbox;
  Scenario s = carry::test::scenario_from("simulation: {duration: 1}\n");
  const std::string path = carry::test::temp_dir("shapes") + "/saved.yaml";
  for (const auto& name : shape_names()) {
    INFO("shape " << name);
    ObstacleDef o = shape_traits(name).example();
    o.center += Eigen::Vector2d(8.0, 0.0);  // clear of the team at the origin
    for (auto& p : o.points) p += Eigen::Vector2d(8.0, 0.0);
    s.course.obstacles = {o};
    save_scenario(s, path);
    const Scenario back = load_scenario(path);
    REQUIRE(back.course.obstacles.size() == 1);
    const ObstacleDef& b = back.course.obstacles[0];
    CHECK(b.shape == name);
    CHECK(outline(b, 16) == outline(o, 16));
  }
}
