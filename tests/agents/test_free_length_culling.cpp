// The gap law's free length skips the points that cannot stop the footprint (outside the
// corridor it sweeps, wholly behind it, or beyond the nearest stop so far) before its slab
// test, and free_at_least stops at the first point that stops it short of a length. The skip must not change a bit: compared here with the slab test of every point (the
// law before the skip, kept below) on random scans, and on points placed where the bounds
// are tight: on the corridor's edges, at the box's corners, just beyond the nearest stop.

#include <catch2/catch.hpp>
#include <cmath>
#include <cstring>
#include <limits>
#include <random>

#include "agents/gap_law.h"

using carry::agents::GapLaw;
using Eigen::Vector2d;

namespace {

// Every point's slab test, as the gap law did it before the skip.
double every_point(const std::vector<Vector2d>& points, const Vector2d& h, const Vector2d& extent) {
  double free = std::numeric_limits<double>::infinity();
  for (const Vector2d& q : points) {
    double enter = -std::numeric_limits<double>::infinity(), leave = std::numeric_limits<double>::infinity();
    bool misses = false;
    for (int k = 0; k < 2; ++k) {
      const double dir = -h(k);
      if (std::abs(dir) < 1e-12) {
        if (std::abs(q(k)) > extent(k)) misses = true;
        continue;
      }
      const double a = (-extent(k) - q(k)) / dir, b = (extent(k) - q(k)) / dir;
      enter = std::max(enter, std::min(a, b));
      leave = std::min(leave, std::max(a, b));
    }
    if (misses || enter > leave || leave < 0.0) continue;
    if (enter >= 0.0) {
      free = std::min(free, enter);
      continue;
    }
    const int k = extent.x() - std::abs(q.x()) < extent.y() - std::abs(q.y()) ? 0 : 1;
    if (h(k) * (q(k) > 0.0 ? 1.0 : -1.0) > 1e-9) free = 0.0;
  }
  return free;
}

bool same_bits(double a, double b) { return std::memcmp(&a, &b, sizeof a) == 0; }

// A heading: mostly any angle, sometimes along an axis or a hair off it (the slab's
// parallel branch), sometimes not of unit length.
Vector2d random_heading(std::mt19937_64& rng) {
  std::uniform_real_distribution<double> angle(-M_PI, M_PI), unit(0.0, 1.0);
  const double pick = unit(rng);
  double a = angle(rng);
  if (pick < 0.15) a = std::round(a / (M_PI / 2)) * (M_PI / 2);
  else if (pick < 0.25) a = std::round(a / (M_PI / 2)) * (M_PI / 2) + (unit(rng) - 0.5) * 2e-12;
  Vector2d h(std::cos(a), std::sin(a));
  if (unit(rng) < 0.2) h *= 0.5 + 1.5 * unit(rng);
  return h;
}

}  // namespace

TEST_CASE("agents: the free length's skipped points change no bit, and free_at_least agrees (random scans, tight points)",
          "[agents][gap]") {
  std::mt19937_64 rng(20261224);
  std::uniform_real_distribution<double> unit(0.0, 1.0), sym(-1.0, 1.0);
  int hits = 0, inside = 0, compared = 0;
  for (int trial = 0; trial < 4000; ++trial) {
    const Vector2d extent(0.05 + 1.5 * unit(rng), 0.05 + 0.8 * unit(rng));
    const Vector2d h = random_heading(rng);
    const Vector2d u = h.normalized(), n(-u.y(), u.x());
    std::vector<Vector2d> points;
    // A ring's worth of hits up to 9 m out, a few inside the box.
    const int count = 1 + static_cast<int>(unit(rng) * 150);
    for (int i = 0; i < count; ++i) {
      const double r = unit(rng) < 0.05 ? unit(rng) * extent.minCoeff() : 9.0 * unit(rng);
      const double a = 2.0 * M_PI * unit(rng);
      points.emplace_back(r * std::cos(a), r * std::sin(a));
    }
    // Tight ones: a corner of the box carried along the heading (the slab's enter == leave),
    // a point on the corridor's edge, and a point just beyond the nearest stop so far.
    for (int i = 0; i < 6; ++i) {
      const Vector2d corner(extent.x() * (unit(rng) < 0.5 ? -1 : 1), extent.y() * (unit(rng) < 0.5 ? -1 : 1));
      const double t = 8.0 * unit(rng) - 1.0;
      points.push_back(corner + t * h);
      const double across = extent.x() * std::abs(u.y()) + extent.y() * std::abs(u.x());
      points.push_back(8.0 * unit(rng) * u + (sym(rng) > 0 ? 1 : -1) * across * n + sym(rng) * 1e-9 * n);
    }
    const double so_far = every_point(points, h, extent);
    if (std::isfinite(so_far) && so_far > 0.0) {
      const double along = extent.x() * std::abs(u.x()) + extent.y() * std::abs(u.y());
      for (int i = 0; i < 4; ++i)
        points.push_back((so_far * h.norm() + along + sym(rng) * 1e-7) * u + sym(rng) * 0.3 * extent.y() * n);
    }
    std::shuffle(points.begin(), points.end(), rng);
    const double want = every_point(points, h, extent), got = GapLaw::free_length_in_frame(points, h, extent);
    INFO("trial " << trial << ": every point " << want << ", with the skip " << got);
    REQUIRE(same_bits(got, want));
    // Whether it reaches a length: any length, and the free length itself and its neighbours.
    for (const double length : {0.1 + 8.0 * unit(rng), want, std::nextafter(want, 0.0), std::nextafter(want, 1e9)}) {
      if (!(length > 0.0) || !std::isfinite(length)) continue;
      INFO("length " << length);
      REQUIRE(GapLaw::free_at_least(points, h, extent, length) == (want >= length));
    }
    ++compared;
    hits += std::isfinite(want) && want > 0.0;
    inside += want == 0.0;
  }
  // The cases that matter occurred: stops ahead, and points within the clearance.
  CHECK(compared == 4000);
  CHECK(hits > 500);
  CHECK(inside > 100);
}

TEST_CASE("agents: the free length from readings is the free length in the footprint's frame",
          "[agents][gap]") {
  std::mt19937_64 rng(7);
  std::uniform_real_distribution<double> unit(0.0, 1.0);
  for (int trial = 0; trial < 500; ++trial) {
    carry::agents::Grasp grasp;
    grasp.known = true;
    grasp.offset = {2.0 * unit(rng) - 1.0, unit(rng) - 0.5};
    grasp.half_extents = {0.5 + unit(rng), 0.2 + 0.5 * unit(rng)};
    grasp.angle = 2.0 * M_PI * unit(rng) - M_PI;
    std::vector<carry::agents::RangeReading> readings(72);
    for (std::size_t j = 0; j < readings.size(); ++j) {
      const double a = 2.0 * M_PI * j / readings.size();
      readings[j] = {Vector2d(std::cos(a), std::sin(a)), 4.0 * unit(rng), unit(rng) < 0.7};
    }
    const double a = 2.0 * M_PI * unit(rng);
    const Vector2d heading(std::cos(a), std::sin(a));
    const auto points = GapLaw::footprint_points(readings, grasp);
    const double c = std::cos(-grasp.angle), s = std::sin(-grasp.angle);
    const Vector2d h(c * heading.x() - s * heading.y(), s * heading.x() + c * heading.y());
    const double want = every_point(points, h, grasp.half_extents + Vector2d::Constant(0.15));
    REQUIRE(same_bits(GapLaw::free_length(readings, heading, grasp, 0.15), want));
  }
}
