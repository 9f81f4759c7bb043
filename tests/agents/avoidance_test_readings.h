#pragma once
// Readings and inputs for the avoidance laws' tests, built by hand: a ring of rays with
// chosen hits, the ring a robot reads of world points, a law's gains, a grasp, an input.

#include <catch2/catch.hpp>
#include <cmath>
#include <string>
#include <utility>
#include <vector>

#include "agents/transport_agent.h"

namespace carry::agents::test {

// A ring of `rays` missed rays, the first along +x, with the readings of `hits` put in.
inline std::vector<RangeReading> ring(int rays, std::vector<std::pair<double, double>> hits = {}) {
  REQUIRE(hits.size() <= static_cast<std::size_t>(rays));  // one ray each
  std::vector<RangeReading> r(rays);
  for (int j = 0; j < rays; ++j) r[j].direction = {std::cos(2 * M_PI * j / rays), std::sin(2 * M_PI * j / rays)};
  for (std::size_t k = 0; k < hits.size(); ++k)
    r[k] = {Eigen::Vector2d(std::cos(hits[k].first), std::sin(hits[k].first)), hits[k].second, true};
  return r;
}

// The readings a robot at `robot` gets of world points (one ray each).
inline std::vector<RangeReading> seen_from(const Eigen::Vector2d& robot, const std::vector<Eigen::Vector2d>& points) {
  std::vector<std::pair<double, double>> hits;
  for (const auto& p : points) {
    const Eigen::Vector2d d = p - robot;
    hits.emplace_back(std::atan2(d.y(), d.x()), d.norm());
  }
  return ring(24, hits);
}

inline AvoidanceGains gains(const std::string& law) {
  AvoidanceGains g;
  g.enabled = true;
  g.law = law;
  if (law != "gap") {  // FIRAS's keys, of firas and vortex
    g.laws[law].set("gain", 0.5);
    g.laws[law].set("influence", 1.2);
  }
  return g;
}

inline Grasp grasp_at(const Eigen::Vector2d& offset) {
  Grasp g;
  g.known = true;
  g.offset = offset;
  g.half_extents = {1.0, 0.5};
  return g;
}

inline AvoidanceInput input(const std::vector<RangeReading>& r, const Grasp& grasp, double t = 0.0) {
  AvoidanceInput in;
  in.readings = &r;
  in.grasp = &grasp;
  in.target_velocity = {0.1, 0.0};
  in.velocity = {0.1, 0.0};
  in.t = t;
  return in;
}

}  // namespace carry::agents::test
