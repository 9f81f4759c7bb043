// The safety filter (agents/safety_filter.h): a constraint worked by hand, a point robot
// driven at a wall, random scans against a brute-force search, and the nearest safe
// velocity against the exhaustive search of every candidate, to the bit.

#include <catch2/catch.hpp>

#include <cmath>
#include <cstdint>
#include <cstring>
#include <limits>
#include <random>

#include "agents/safety_filter.h"

using namespace carry::agents;
using Catch::Matchers::WithinAbs;

namespace {

// A ring of `rays` over `range` from x (world, first ray along +x) against the wall x = wall.
std::vector<RangeReading> ring_at_wall(const Eigen::Vector2d& at, double wall, int rays, double range) {
  std::vector<RangeReading> out(rays);
  for (int j = 0; j < rays; ++j) {
    const double a = 2.0 * M_PI * j / rays;
    out[j].direction = {std::cos(a), std::sin(a)};
    const double d = out[j].direction.x() > 1e-12 ? (wall - at.x()) / out[j].direction.x() : INFINITY;
    out[j].hit = d <= range;
    out[j].distance = out[j].hit ? d : range;
  }
  return out;
}

// The search nearest_safe_velocity() replaced, as it was: every candidate (each line's
// nearest point, each pair's meeting) tested against every constraint, the nearest safe one
// kept (the first of equals). With its own copy of the slack.
Eigen::Vector2d exhaustive_nearest_safe(const std::vector<VelocityConstraint>& cs, const Eigen::Vector2d& wanted) {
  const auto meets = [&](const Eigen::Vector2d& v) {
    for (const auto& c : cs)
      if (c.u.dot(v) > c.bound + 1e-12) return false;
    return true;
  };
  if (meets(wanted)) return wanted;
  Eigen::Vector2d best = Eigen::Vector2d::Zero();
  double best_d = std::numeric_limits<double>::infinity();
  const auto consider = [&](const Eigen::Vector2d& v) {
    const double d = (v - wanted).squaredNorm();
    if (d < best_d && meets(v)) best = v, best_d = d;
  };
  for (const auto& c : cs) consider(wanted - (c.u.dot(wanted) - c.bound) * c.u);
  for (std::size_t i = 0; i < cs.size(); ++i)
    for (std::size_t j = i + 1; j < cs.size(); ++j) {
      const Eigen::Vector2d &a = cs[i].u, &b = cs[j].u;
      const double det = a.x() * b.y() - a.y() * b.x();
      if (std::abs(det) < 1e-12) continue;
      consider({(cs[i].bound * b.y() - cs[j].bound * a.y()) / det, (a.x() * cs[j].bound - b.x() * cs[i].bound) / det});
    }
  return best_d < std::numeric_limits<double>::infinity() ? best : Eigen::Vector2d::Zero();
}

bool same_bits(double a, double b) {
  std::uint64_t x, y;
  std::memcpy(&x, &a, sizeof x);
  std::memcpy(&y, &b, sizeof y);
  return x == y;
}

}  // namespace

TEST_CASE("safety: one hit ahead bounds the speed towards it at rate (d - margin), by hand", "[agents][safety]") {
  SafetyGains g;
  g.margin = 0.2;
  g.rate = 0.5;
  RangeReading ahead;
  ahead.direction = {1.0, 0.0};
  ahead.distance = 0.3;
  ahead.hit = true;
  // u . v <= 0.5 (0.3 - 0.2) = 0.05: of (0.1, 0.04) the x part is cut to 0.05, the y part kept.
  const Eigen::Vector2d v = safe_velocity({ahead}, {0.1, 0.04}, 0.0, 0.0, g);
  CHECK_THAT(v.x(), WithinAbs(0.05, 1e-15));
  CHECK_THAT(v.y(), WithinAbs(0.04, 1e-15));
  // A scan 0.1 s old, the robot at up to 0.2 m/s since: d taken as 0.3 - 0.02, bound 0.04.
  CHECK_THAT(safe_velocity({ahead}, {0.1, 0.0}, 0.1, 0.2, g).x(), WithinAbs(0.04, 1e-15));
  // Away from it, or clear of it: untouched.
  CHECK(safe_velocity({ahead}, {-0.1, 0.03}, 0.0, 0.0, g) == Eigen::Vector2d(-0.1, 0.03));
  ahead.hit = false;
  CHECK(safe_velocity({ahead}, {0.1, 0.0}, 0.0, 0.0, g) == Eigen::Vector2d(0.1, 0.0));
}

TEST_CASE("safety: a robot driven at a wall stops at the margin, and one heading along it keeps going",
          "[agents][safety]") {
  SafetyGains g;
  g.margin = 0.2;
  g.rate = 1.0;
  const double wall = 2.0, dt = 0.002, speed = 0.1;
  for (const double scan_period : {dt, 0.05}) {  // a scan every tick, or at 20 Hz held between
    for (const double heading_deg : {0.0, 45.0}) {
      INFO("scan period " << scan_period << ", heading " << heading_deg << " deg from the wall's normal");
      const double h = heading_deg * M_PI / 180.0;
      const Eigen::Vector2d wanted = speed * Eigen::Vector2d(std::cos(h), std::sin(h));
      Eigen::Vector2d at(0.0, 0.0), v = Eigen::Vector2d::Zero();
      std::vector<RangeReading> scan;
      double scanned_at = -1.0, lowest = INFINITY;
      for (int k = 0; k * dt < 60.0; ++k) {
        const double t = k * dt;
        if (scanned_at < 0.0 || t - scanned_at >= scan_period - 1e-12) scan = ring_at_wall(at, wall, 72, 4.0), scanned_at = t;
        v = safe_velocity(scan, wanted, t - scanned_at, speed, g);
        at += dt * v;  // the robot's velocity is its command
        lowest = std::min(lowest, wall - at.x());
      }
      CHECK(lowest >= g.margin - 1e-9);  // never nearer than the margin
      // No longer approaching; a held scan leaves a cycle in which the robot creeps forward
      // after each scan and back as the scan ages: |x'| <= rate speed period / 2.
      CHECK(std::abs(v.x()) <= 1e-3 + g.rate * speed * scan_period / 2.0);
      if (heading_deg == 0.0) {
        // By hand: only the ray along the normal binds (an oblique ray's bound, d / cos^2 a -
        // margin / cos a, is looser while d >= margin), so x' = min(v, rate (d - margin)): from
        // d = 0.3 m (t = 17 s) the gap to the margin decays as e^{-(t - 17)}, nothing 43 s
        // later. A scan up to 0.05 s old is taken as up to 5 mm nearer: the stop is that much off.
        CHECK(wall - at.x() <= g.margin + speed * 0.05 + 1e-6);
        CHECK(wall - at.x() <= g.margin + (scan_period > dt ? speed * scan_period : 1e-12) + 1e-9);
      } else {
        // Along the wall it slows (each hit is taken as an obstacle point of its own, which
        // sliding would approach) but does not stop.
        CHECK(v.y() > 0.3 * wanted.y());
      }
    }
  }
}

TEST_CASE("safety: on random scans the filtered velocity meets every constraint and none is nearer",
          "[agents][safety]") {
  std::mt19937_64 rng(25);
  std::uniform_real_distribution<double> unit(0.0, 1.0);
  int filtered = 0, infeasible = 0;
  for (int trial = 0; trial < 400; ++trial) {
    std::vector<RangeReading> scan(1 + trial % 40);
    for (auto& r : scan) {
      const double a = 2.0 * M_PI * unit(rng);
      r.direction = {std::cos(a), std::sin(a)};
      r.distance = 0.05 + 1.5 * unit(rng);  // some within the margin
      r.hit = unit(rng) < 0.7;
    }
    SafetyGains g;
    g.margin = 0.1 + 0.2 * unit(rng);
    g.rate = 0.2 + 2.0 * unit(rng);
    const double a = 2.0 * M_PI * unit(rng);
    const Eigen::Vector2d wanted = 0.3 * unit(rng) * Eigen::Vector2d(std::cos(a), std::sin(a));
    const double age = 0.05 * unit(rng), speed = 0.2 * unit(rng);
    const Eigen::Vector2d v = safe_velocity(scan, wanted, age, speed, g);
    INFO("trial " << trial);
    // Every hit's constraint, pruned or not.
    std::vector<VelocityConstraint> all;
    for (const auto& r : scan)
      if (r.hit) all.push_back({r.direction, g.rate * (r.distance - speed * age - g.margin)});
    const auto safe = [&](const Eigen::Vector2d& x) {
      for (const auto& c : all)
        if (c.u.dot(x) > c.bound + 1e-9) return false;
      return true;
    };
    if (v.isZero() && !safe(v)) {  // none is safe: then no sample may be either
      ++infeasible;
    } else {
      REQUIRE(safe(v));
    }
    filtered += v != wanted;
    // No safe sample near wanted is nearer to it than the answer.
    const double best = (v - wanted).norm();
    for (int k = 0; k < 3000; ++k) {
      const double r = (best + 0.3) * std::sqrt(unit(rng)), b = 2.0 * M_PI * unit(rng);
      const Eigen::Vector2d x = wanted + r * Eigen::Vector2d(std::cos(b), std::sin(b));
      if (safe(x)) REQUIRE((x - wanted).norm() >= best - 1e-9);
    }
  }
  CHECK(filtered > 100);  // the constraints bound in many trials, not only in a few
}

TEST_CASE("safety: the footprint's constraints are the clearances of the grasp's box, by hand",
          "[agents][safety]") {
  SafetyGains g;
  g.margin = 0.1;
  g.rate = 2.0;
  // A 2 m x 1 m box; the robot at its back edge's middle, (-1, 0) from its centre.
  Grasp grasp;
  grasp.known = true;
  grasp.offset = {-1.0, 0.0};
  grasp.half_extents = {1.0, 0.5};
  const auto hit = [](double deg, double d) {
    RangeReading r;
    r.direction = {std::cos(deg * M_PI / 180.0), std::sin(deg * M_PI / 180.0)};
    r.distance = d;
    r.hit = true;
    return r;
  };
  const Eigen::Vector2d fast(5.0, 0.0);  // wanted far beyond every bound: nothing pruned
  SECTION("unturned: ahead of the front edge, beside the side, and inside the box") {
    // Ahead, 3 m from the robot: 1 m beyond the front edge, normal +x, bound 2 (1 - 0.1).
    // Left, 1.5 m: (-1, 1.5) from the centre, 1 m beyond the side, normal +y.
    const auto cs = footprint_constraints({hit(0, 3.0), hit(90, 1.5)}, grasp, 0.0, fast, 0.0, 0.0, g);
    REQUIRE(cs.size() == 2);
    CHECK_THAT(cs[0].u.x(), WithinAbs(1.0, 1e-15));
    CHECK_THAT(cs[0].u.y(), WithinAbs(0.0, 1e-15));
    CHECK_THAT(cs[0].bound, WithinAbs(1.8, 1e-12));
    CHECK_THAT(cs[1].u.x(), WithinAbs(0.0, 1e-15));
    CHECK_THAT(cs[1].u.y(), WithinAbs(1.0, 1e-15));
    CHECK_THAT(cs[1].bound, WithinAbs(1.8, 1e-12));
    // Ahead 1.95 m: (0.95, 0), 5 cm inside the front edge (an obstacle that a grasp known only
    // roughly draws inside the box): bound 2 (-0.05 - 0.1) along its ray +x, which asks the
    // robot to back off. At (0.5, 0.2), along the ray to it: 0.3 m below the side y = 0.5.
    const double up = std::atan2(0.2, 1.5);
    const auto inside = footprint_constraints({hit(0, 1.95), hit(up * 180.0 / M_PI, std::hypot(1.5, 0.2))}, grasp,
                                              0.0, fast, 0.0, 0.0, g);
    REQUIRE(inside.size() == 2);
    CHECK_THAT(inside[0].u.x(), WithinAbs(1.0, 1e-15));
    CHECK_THAT(inside[0].u.y(), WithinAbs(0.0, 1e-15));
    CHECK_THAT(inside[0].bound, WithinAbs(2.0 * (-0.05 - 0.1), 1e-12));
    CHECK_THAT(inside[1].u.x(), WithinAbs(std::cos(up), 1e-12));
    CHECK_THAT(inside[1].u.y(), WithinAbs(std::sin(up), 1e-12));
    CHECK_THAT(inside[1].bound, WithinAbs(2.0 * (-0.3 - 0.1), 1e-12));
    CHECK(nearest_safe_velocity(inside, {0.1, 0.0}).x() < 0.0);  // backs off
    // The same hits on rays that meet the team (a learnt distance >= 0): its range noise, skipped.
    CHECK(footprint_constraints({hit(0, 1.95), hit(0, 3.0)}, grasp, 0.0, fast, 0.0, 0.0, g, {0.02, -1.0}).size() == 1);
    CHECK(footprint_constraints({hit(0, 1.95)}, grasp, 0.0, fast, 0.0, 0.0, g, {-1.0}).size() == 1);
    // A corner: 45 deg, 2 sqrt(2) m: (1, 2) from the centre, (0, 1.5) beyond the corner (1, 0.5).
    const auto corner = footprint_constraints({hit(45, 2.0 * std::sqrt(2.0))}, grasp, 0.0, fast, 0.0, 0.0, g);
    REQUIRE(corner.size() == 1);
    CHECK_THAT(corner[0].u.y(), WithinAbs(1.0, 1e-12));
    CHECK_THAT(corner[0].bound, WithinAbs(2.0 * (1.5 - 0.1), 1e-12));
    // (2.5, 1.5) from the centre: (1.5, 1) beyond the corner, along its diagonal.
    const auto diag = footprint_constraints({hit(std::atan2(1.5, 3.5) * 180.0 / M_PI, std::hypot(3.5, 1.5))}, grasp,
                                            0.0, fast, 0.0, 0.0, g);
    REQUIRE(diag.size() == 1);
    CHECK_THAT(diag[0].u.x(), WithinAbs(1.5 / std::hypot(1.5, 1.0), 1e-12));
    CHECK_THAT(diag[0].bound, WithinAbs(2.0 * (std::hypot(1.5, 1.0) - 0.1), 1e-12));
  }
  SECTION("turned by 90 deg: the arm and the box turn with the team") {
    // The robot now at (0, -1) from the centre, the box 1 m wide in x, 2 m in y. A hit along
    // +x at 2.5 m: (2.5, -1) from the centre, 2 m beyond the side x = 0.5, normal +x.
    const auto cs = footprint_constraints({hit(0, 2.5)}, grasp, M_PI / 2.0, fast, 0.0, 0.0, g);
    REQUIRE(cs.size() == 1);
    CHECK_THAT(cs[0].u.x(), WithinAbs(1.0, 1e-12));
    CHECK_THAT(cs[0].u.y(), WithinAbs(0.0, 1e-12));
    CHECK_THAT(cs[0].bound, WithinAbs(2.0 * (2.0 - 0.1), 1e-12));
    // The scan's age at the robot's speed: taken as 0.1 s x 0.5 m/s nearer.
    const auto old = footprint_constraints({hit(0, 2.5)}, grasp, M_PI / 2.0, fast, 0.1, 0.5, g);
    CHECK_THAT(old[0].bound, WithinAbs(2.0 * (2.0 - 0.05 - 0.1), 1e-12));
  }
  SECTION("without a known grasp: the robot's own point, as safety_constraints") {
    grasp.known = false;
    const auto cs = footprint_constraints({hit(0, 3.0)}, grasp, 0.0, fast, 0.0, 0.0, g);
    REQUIRE(cs.size() == 1);
    CHECK_THAT(cs[0].bound, WithinAbs(2.0 * (3.0 - 0.1), 1e-12));
  }
}

TEST_CASE("safety: avoidance.safety's keys take their defaults and reject bad values", "[agents][safety]") {
  const Params p = safety_params(Params{});
  CHECK_FALSE(p.flag("enabled"));
  const SafetyGains g = safety_gains(p);
  CHECK(g.margin == 0.1);
  CHECK(g.rate == 1.0);
  CHECK(g.brake == 0.0);
  CHECK(g.brake_integral == 0.0);
  CHECK(g.speed_limit == 0.0);
  Params bad;
  bad.set("rate", 0.0);
  CHECK_THROWS_WITH(safety_params(bad), Catch::Contains("avoidance.safety") && Catch::Contains("rate"));
  Params negative;
  negative.set("brake_integral", -1.0);
  CHECK_THROWS_WITH(safety_params(negative), Catch::Contains("avoidance.safety") && Catch::Contains("brake_integral"));
  Params given;
  given.set("brake_integral", 50.0);
  CHECK(safety_gains(safety_params(given)).brake_integral == 50.0);
  given.set("speed_limit", 2.0);
  CHECK(safety_gains(safety_params(given)).speed_limit == 2.0);
  Params limit_alone;  // a barrier of the brake: without brake or brake_integral it would do nothing
  limit_alone.set("speed_limit", 2.0);
  CHECK_THROWS_WITH(safety_params(limit_alone), Catch::Contains("speed_limit") && Catch::Contains("brake"));
  negative.set("brake_integral", 0.0);
  negative.set("speed_limit", -1.0);
  CHECK_THROWS_WITH(safety_params(negative), Catch::Contains("speed_limit"));
  Params unknown;
  unknown.set("gain", 1.0);
  CHECK_THROWS_WITH(safety_params(unknown), Catch::Contains("gain"));
}

// Random sets of up to 60 constraints, with the cases where the order of the search could
// tell: repeated constraints (equal candidates), parallel and opposite lines, sets that no
// velocity meets, walls of a ring's rays at one distance (many candidates at one distance).
TEST_CASE("safety: the nearest safe velocity is the exhaustive search's, to the bit", "[agents][safety]") {
  std::mt19937_64 rng(2612);
  std::uniform_real_distribution<double> unit(0.0, 1.0);
  int moved = 0, none = 0;
  for (int trial = 0; trial < 3000; ++trial) {
    const int n = 1 + trial % 60;
    std::vector<VelocityConstraint> cs;
    for (int k = 0; k < n; ++k) {
      const int kind = static_cast<int>(8 * unit(rng));
      if (kind == 0 && !cs.empty()) {  // a repeat of an earlier constraint
        cs.push_back(cs[static_cast<std::size_t>(unit(rng) * static_cast<double>(cs.size()))]);
      } else if (kind == 1 && !cs.empty()) {  // the opposite of an earlier one, its bound redrawn
        cs.push_back({-cs.back().u, 0.3 * unit(rng) - 0.15});
      } else if (kind == 2) {  // one of a ring's rays to a wall at x = 0.15: bound rate (d - margin)
        const double a = M_PI * (unit(rng) - 0.5);
        const Eigen::Vector2d u(std::cos(a), std::sin(a));
        cs.push_back({u, 0.15 / u.x() - 0.1});
      } else {
        const double a = 2.0 * M_PI * unit(rng);
        cs.push_back({{std::cos(a), std::sin(a)}, 0.4 * unit(rng) - 0.1});
      }
    }
    const double a = 2.0 * M_PI * unit(rng);
    const Eigen::Vector2d wanted = 0.3 * unit(rng) * Eigen::Vector2d(std::cos(a), std::sin(a));
    const Eigen::Vector2d fast = nearest_safe_velocity(cs, wanted), slow = exhaustive_nearest_safe(cs, wanted);
    INFO("trial " << trial << ", " << n << " constraints: " << fast.transpose() << " against " << slow.transpose());
    REQUIRE(same_bits(fast.x(), slow.x()));
    REQUIRE(same_bits(fast.y(), slow.y()));
    moved += fast != wanted;
    none += fast.isZero() && wanted.norm() > 0.0;
  }
  CHECK(moved > 1000);  // the constraints bound in most trials
  CHECK(none > 10);     // and some sets had no safe velocity, or only zero
}
