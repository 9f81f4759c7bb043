// Range rays against analytic distances, and what they must not see.

#include <catch2/catch.hpp>
#include <cmath>

#include "obstacles/obstacle_fixtures.h"
#include "obstacles/range_sensor.h"
#include "sandbox/model/scenario_loader.h"
#include "sandbox/simulation/world.h"
#include "test_support.h"

using namespace carry;
using Catch::Matchers::WithinAbs;

namespace {

std::vector<obstacles::RangeRay> sense(const std::vector<obstacles::ObstacleDef>& obs, const Eigen::Vector2d& at,
                                       int rays = 72, double range = 5.0) {
  b2World world(b2Vec2(0, 0));
  b2BodyDef def;
  b2Body* body = world.CreateBody(&def);
  for (std::size_t i = 0; i < obs.size(); ++i) obstacles::add_fixtures(body, obs[i], int(i));
  obstacles::RangeSensor sensor({rays, range, 0.0}, 1);
  std::vector<obstacles::RangeRay> out;
  sensor.sense(world, at, out);
  return out;
}

// Distance along the unit ray d from o to the circle (c, r); < 0 if it misses.
double ray_circle(const Eigen::Vector2d& o, const Eigen::Vector2d& d, const Eigen::Vector2d& c, double r) {
  const Eigen::Vector2d m = o - c;
  const double b = m.dot(d), disc = b * b - (m.squaredNorm() - r * r);
  if (disc < 0) return -1;
  const double t = -b - std::sqrt(disc);
  return t >= 0 ? t : -1;
}

// Slab method in the box's own frame.
double ray_box(const Eigen::Vector2d& o, const Eigen::Vector2d& d, const Eigen::Vector2d& c,
               const Eigen::Vector2d& size, double angle) {
  const Eigen::Vector2d ex(std::cos(angle), std::sin(angle)), ey(-ex.y(), ex.x());
  const Eigen::Vector2d lo = o - c, ol(lo.dot(ex), lo.dot(ey)), dl(d.dot(ex), d.dot(ey));
  double t0 = -INFINITY, t1 = INFINITY;
  for (int k = 0; k < 2; ++k) {
    const double h = size(k) / 2;
    if (std::abs(dl(k)) < 1e-12) {
      if (std::abs(ol(k)) > h) return -1;
      continue;
    }
    double a = (-h - ol(k)) / dl(k), b = (h - ol(k)) / dl(k);
    if (a > b) std::swap(a, b);
    t0 = std::max(t0, a);
    t1 = std::min(t1, b);
  }
  return (t0 <= t1 && t0 >= 0) ? t0 : -1;
}

}  // namespace

TEST_CASE("obstacles: rays read the analytic distance to a circle within 1 mm", "[obstacles][sensing]") {
  obstacles::ObstacleDef c;
  c.shape = "circle";
  c.center = {2.0, 0.7};
  c.radius = 0.6;
  const Eigen::Vector2d at(0.1, -0.2);
  int hits = 0;
  for (const auto& r : sense({c}, at)) {
    const double t = ray_circle(at, r.direction, c.center, c.radius);
    CHECK(r.hit == (t >= 0 && t <= 5.0));
    if (r.hit) {
      ++hits;
      CHECK_THAT(r.distance, WithinAbs(t, 1e-3));
    }
  }
  CHECK(hits >= 5);
}

TEST_CASE("obstacles: rays read the analytic distance to a rotated box within 1 mm", "[obstacles][sensing]") {
  obstacles::ObstacleDef b;
  b.shape = "box";
  b.center = {-1.5, 1.0};
  b.size = {1.2, 0.5};
  b.angle = 0.6;
  const Eigen::Vector2d at(0.3, 0.0);
  int hits = 0;
  for (const auto& r : sense({b}, at, 180)) {
    const double t = ray_box(at, r.direction, b.center, b.size, b.angle);
    // Box2D pads polygons with a 5 mm skin only for contacts, not for ray casts.
    CHECK(r.hit == (t >= 0 && t <= 5.0));
    if (r.hit) {
      ++hits;
      CHECK_THAT(r.distance, WithinAbs(t, 1e-3));
    }
  }
  CHECK(hits >= 10);
}

TEST_CASE("obstacles: without occlusion rays see neither the payload nor the teammates", "[obstacles][sensing]") {
  // Robots around the payload, each sensing: with no obstacle every ray misses,
  // though half of them cross the payload and others cross teammates.
  sandbox::Scenario sc = carry::test::scenario_from("robots: {count: 8, placement: even}\n"
                                                     "sensing: {rays: 32, range: 3.0, occlusion: false}\n");
  {
    sandbox::World w(sandbox::world_def(sc));
    obstacles::RangeSensor sensor(sc.sensing.sensor, 1);
    std::vector<obstacles::RangeRay> rays;
    for (int i = 0; i < w.robot_count(); ++i) {
      sensor.sense(w.box2d(), w.robot_position(i), rays);
      for (const auto& r : rays) CHECK_FALSE(r.hit);
    }
  }
  // An obstacle behind the payload is seen through it, at its true distance.
  sc = carry::test::scenario_from("robots: {attach: [[-1.0, 0.0]]}\n"
                                   "course: {obstacles: [{type: circle, center: [3.0, 0.0], radius: 0.5}]}\n"
                                   "sensing: {rays: 4, range: 5.0, occlusion: false}\n");
  sandbox::World w(sandbox::world_def(sc));
  obstacles::RangeSensor sensor(sc.sensing.sensor, 1);
  std::vector<obstacles::RangeRay> rays;
  sensor.sense(w.box2d(), w.robot_position(0), rays);
  REQUIRE(rays[0].hit);  // ray 0 points along +x, through the payload
  CHECK_THAT(rays[0].distance, WithinAbs(3.5, 1e-3));
}

TEST_CASE("obstacles: sensor noise is Gaussian with the given spread and repeats for a seed", "[obstacles][sensing]") {
  obstacles::ObstacleDef wall;
  wall.shape = "wall";
  wall.points = {{2.0, -50.0}, {2.0, 50.0}};
  b2World world(b2Vec2(0, 0));
  b2BodyDef def;
  obstacles::add_fixtures(world.CreateBody(&def), wall, 0);
  obstacles::RangeSensor a({1, 5.0, 0.05}, 7), b({1, 5.0, 0.05}, 7);
  std::vector<obstacles::RangeRay> ra, rb;
  double sum = 0, sum2 = 0;
  const int n = 4000;
  for (int k = 0; k < n; ++k) {
    a.sense(world, {0, 0}, ra);
    b.sense(world, {0, 0}, rb);
    REQUIRE(ra[0].distance == rb[0].distance);
    sum += ra[0].distance - 2.0;
    sum2 += (ra[0].distance - 2.0) * (ra[0].distance - 2.0);
  }
  const double mean = sum / n, sd = std::sqrt(sum2 / n - mean * mean);
  CHECK(std::abs(mean) < 4 * 0.05 / std::sqrt(n));
  CHECK(std::abs(sd - 0.05) < 0.003);
}
