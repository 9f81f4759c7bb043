// The ring casts each shape only against the rays that can meet it: on random worlds, scans
// and rings, its readings are those of casting every ray against every shape within reach.

#include <catch2/catch.hpp>
#include <cmath>
#include <random>

#include "obstacles/obstacle_fixtures.h"
#include "obstacles/range_sensor.h"
#include "sandbox/model/scenario_loader.h"
#include "sandbox/simulation/world.h"
#include "test_support.h"

using namespace carry;

namespace {

// Every ray against every fixture the ring's box meets: how the sensor cast before culling.
std::vector<obstacles::RangeRay> every_ray_every_shape(const b2World& world, const obstacles::RangeSensorDef& def,
                                                       const Eigen::Vector2d& origin, double turn,
                                                       const b2Fixture* own) {
  struct All : b2QueryCallback {
    std::vector<std::pair<b2Fixture*, int>> found;
    uint16 categories = obstacles::kObstacleCategory;
    const b2Fixture* own = nullptr;
    bool ReportFixture(b2Fixture* f) override {
      if ((f->GetFilterData().categoryBits & categories) != 0 && f != own)
        for (int c = 0; c < f->GetShape()->GetChildCount(); ++c) found.emplace_back(f, c);
      return true;
    }
  } query;
  if (def.occlusion) query.categories |= obstacles::kTeamCategory, query.own = own;
  const b2Vec2 o(float(origin.x()), float(origin.y()));
  const float r = float(def.range);
  b2AABB box;
  box.lowerBound = o - b2Vec2(r, r);
  box.upperBound = o + b2Vec2(r, r);
  world.QueryAABB(&query, box);
  std::vector<obstacles::RangeRay> out(def.rays);
  const bool full = def.fov_deg >= 360.0;
  const double fov = def.fov_deg * M_PI / 180.0;
  for (int j = 0; j < def.rays; ++j) {
    const double a = full ? 2.0 * M_PI * j / def.rays : -0.5 * fov + fov * (j + 0.5) / def.rays;
    const Eigen::Vector2d u(std::cos(a), std::sin(a));
    const double ct = std::cos(turn), st = std::sin(turn);
    out[j].direction = turn == 0.0 ? u : Eigen::Vector2d(ct * u.x() - st * u.y(), st * u.x() + ct * u.y());
    b2RayCastInput in;
    in.p1 = o;
    in.p2 = o + r * b2Vec2(float(out[j].direction.x()), float(out[j].direction.y()));
    in.maxFraction = 1.0f;
    for (const auto& [f, child] : query.found) {
      b2RayCastOutput hit;
      if (f->RayCast(&hit, in, child) && hit.fraction < in.maxFraction) in.maxFraction = hit.fraction, out[j].hit = true;
    }
    out[j].distance = out[j].hit ? in.maxFraction * def.range : def.range;
  }
  return out;
}

// A course of every kind of shape within 6 m of the team, drawn from `rng`.
std::vector<obstacles::ObstacleDef> random_course(std::mt19937_64& rng) {
  std::uniform_real_distribution<double> pos(-6.0, 6.0), size(0.1, 1.5), angle(-M_PI, M_PI);
  std::vector<obstacles::ObstacleDef> course;
  for (int k = 0; k < 14; ++k) {
    obstacles::ObstacleDef o;
    const Eigen::Vector2d c(pos(rng), pos(rng));
    if (c.norm() < 1.8) continue;  // clear of the payload
    switch (k % 5) {
      case 0: o.shape = "circle", o.center = c, o.radius = 0.5 * size(rng); break;
      case 1: o.shape = "box", o.center = c, o.size = {size(rng), size(rng)}, o.angle = angle(rng); break;
      case 2:
        o.shape = "polygon";
        for (int v = 0; v < 5; ++v)  // convex: points on a circle in order
          o.points.push_back(c + 0.6 * Eigen::Vector2d(std::cos(1.2 * v + 0.3), std::sin(1.2 * v + 0.3)));
        break;
      case 3: o.shape = "wall", o.points = {c, c + 2.0 * Eigen::Vector2d(std::cos(angle(rng)), std::sin(angle(rng)))}; break;
      default: {
        o.shape = "polyline";
        Eigen::Vector2d p = c;
        for (int v = 0; v < 4; ++v) o.points.push_back(p), p += Eigen::Vector2d(size(rng), pos(rng) / 6.0);
      }
    }
    course.push_back(o);
  }
  return course;
}

}  // namespace

TEST_CASE("obstacles: a ring that casts each shape against the rays it can meet reads as one that casts them all",
          "[obstacles][sensing]") {
  std::mt19937_64 rng(20261217);
  std::uniform_real_distribution<double> unit(0.0, 1.0);
  int scans = 0, hits = 0, team_hits = 0;
  for (int world_k = 0; world_k < 20; ++world_k) {
    sandbox::Scenario sc = carry::test::scenario_from("robots: {count: 6, placement: even}\n");
    sc.course.obstacles = random_course(rng);
    sandbox::World w(sandbox::world_def(sc));
    for (int k = 0; k < 40; ++k) {
      obstacles::RangeSensorDef def;
      def.rays = 1 + static_cast<int>(unit(rng) * 180);
      def.range = 0.5 + 8.0 * unit(rng);
      def.occlusion = unit(rng) < 0.6;
      def.fov_deg = unit(rng) < 0.5 ? 360.0 : 10.0 + 340.0 * unit(rng);
      double turn = def.fov_deg < 360.0 || unit(rng) < 0.5 ? 2.0 * M_PI * unit(rng) - M_PI : 0.0;
      if (k % 11 == 5) turn += 14.0 * M_PI * (unit(rng) - 0.5);  // a heading that has turned several times
      // From a robot's mount (just off the payload), or anywhere: in shapes, on walls, far.
      const int robot = k % w.robot_count();
      Eigen::Vector2d at = w.robot_position(robot);
      at = k % 2 == 0 ? Eigen::Vector2d(at + 0.01 * (at - w.payload_position()).normalized())
                      : Eigen::Vector2d(12.0 * unit(rng) - 6.0, 12.0 * unit(rng) - 6.0);
      if (k % 7 == 3 && !sc.course.obstacles.empty() && !sc.course.obstacles[0].points.empty())
        at = sc.course.obstacles[0].points[0];  // exactly on a vertex
      obstacles::RangeSensor sensor(def, 1);
      std::vector<obstacles::RangeRay> culled;
      sensor.sense(w.box2d(), at, culled, turn, w.robot_fixture(robot));
      const auto all = every_ray_every_shape(w.box2d(), def, at, turn, w.robot_fixture(robot));
      REQUIRE(culled.size() == all.size());
      for (std::size_t j = 0; j < all.size(); ++j) {
        INFO("world " << world_k << ", scan " << k << ", ray " << j << " of " << def.rays << ", fov " << def.fov_deg
                      << ", range " << def.range << ", occlusion " << def.occlusion);
        REQUIRE(culled[j].hit == all[j].hit);
        REQUIRE(std::abs(culled[j].distance - all[j].distance) <= 1e-6);
        REQUIRE((culled[j].direction - all[j].direction).norm() <= 1e-12);
        hits += all[j].hit;
        team_hits += all[j].hit && def.occlusion && k % 2 == 0 && all[j].distance < 0.1;
      }
      ++scans;
    }
  }
  // The comparison covered rays that met obstacles and rays stopped by the team.
  CHECK(scans == 800);
  CHECK(hits > 10000);
  CHECK(team_hits > 1000);
}
