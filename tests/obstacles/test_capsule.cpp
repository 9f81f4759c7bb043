// The capsule shape (obstacles/shapes/capsule.cpp) by hand: inside within the radius of its
// segment, bounds, outline on the boundary, its three Box2D fixtures, and a course with one
// read, written and run.

#include <catch2/catch.hpp>
#include <cmath>

#include "obstacles/obstacle.h"
#include "obstacles/shape.h"
#include "sandbox/model/scenario_loader.h"
#include "sandbox/model/scenario_writer.h"
#include "sandbox/simulation/simulation.h"
#include "sandbox/simulation/world.h"
#include "test_support.h"

using namespace carry::obstacles;
using Catch::Matchers::WithinAbs;

namespace {

ObstacleDef capsule() {  // along x from (0, 0) to (2, 0), radius 0.5
  ObstacleDef o;
  o.shape = "capsule";
  o.points = {{0.0, 0.0}, {2.0, 0.0}};
  o.radius = 0.5;
  return o;
}

}  // namespace

TEST_CASE("obstacles: a capsule holds the points within its radius of its segment", "[obstacles][capsule]") {
  const ObstacleDef o = capsule();
  CHECK(geometry_error(o).empty());
  CHECK(contains(o, {1.0, 0.49}));    // beside the middle
  CHECK_FALSE(contains(o, {1.0, 0.51}));
  CHECK(contains(o, {-0.35, 0.35}));  // round the end: 0.495 from (0, 0)
  CHECK_FALSE(contains(o, {-0.36, 0.36}));  // 0.509
  CHECK_FALSE(contains(o, {-0.45, 0.45}));  // inside the box corner of the bounds, outside the cap
  Eigen::Vector2d lo, hi;
  bounds(o, lo, hi);
  CHECK(lo == Eigen::Vector2d(-0.5, -0.5));
  CHECK(hi == Eigen::Vector2d(2.5, 0.5));
  for (const auto& p : outline(o, 32)) {
    const double x = std::clamp(p.x(), 0.0, 2.0);
    CHECK_THAT((p - Eigen::Vector2d(x, 0.0)).norm(), WithinAbs(0.5, 1e-12));  // on the boundary
  }
  CHECK(is_closed("capsule"));
  CHECK(shape_traits("capsule").fixtures(o).size() == 3);  // two discs and a box
  ObstacleDef bad = o;
  bad.points[1] = bad.points[0];
  CHECK_THAT(geometry_error(bad), Catch::Matchers::Contains("at least 1 mm apart"));
  bad = o;
  bad.radius = 0.0;
  CHECK_THAT(geometry_error(bad), Catch::Matchers::Contains("radius above 1 mm"));
}

TEST_CASE("obstacles: a capsule in a course is read, saved, read back, and stops the team", "[obstacles][capsule]") {
  using namespace carry::sandbox;
  const Scenario s = carry::test::scenario_from(R"(
robots: {count: 6, placement: even}
task: {v_des: 0.1, heading_deg: 0}
course:
  obstacles:
    - {type: capsule, from: [3.0, -2.0], to: [3.0, 2.0], radius: 0.3}
simulation: {duration: 60}
)");
  REQUIRE(s.course.obstacles.size() == 1);
  CHECK(s.course.obstacles[0].shape == "capsule");
  const std::string path = carry::test::temp_dir("capsule") + "/saved.yaml";
  save_scenario(s, path);
  const Scenario back = load_scenario(path);
  CHECK(back.course.obstacles[0].points == s.course.obstacles[0].points);
  CHECK(back.course.obstacles[0].radius == 0.3);
  // The team heads along +x into the capsule across its way: its front stops at the capsule,
  // 3.0 - 0.3 m from the origin, less the payload's half width and a robot's radius.
  Simulation sim(s);
  while (!sim.finished()) sim.step();
  const double front = sim.world().payload_position().x() + 1.0;  // the payload is 2 m long
  CHECK(front < 2.7 + 1e-2);
  CHECK(front > 2.3);
}
