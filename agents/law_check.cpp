#include "agents/law_check.h"

#include <cmath>
#include <memory>
#include <random>
#include <sstream>
#include <vector>

#include "agents/avoidance_law.h"
#include "agents/control_law.h"
#include "agents/transport_agent.h"

namespace carry::agents {

namespace {

std::vector<Measurement> readings(std::uint32_t seed, int ticks) {
  std::mt19937 rng(seed);
  std::uniform_real_distribution<double> v(-0.2, 0.2), d(0.05, 1.5), angle(0.0, 2.0 * M_PI);
  std::vector<Measurement> out;
  for (int k = 0; k < ticks; ++k) {
    Measurement m;
    m.velocity = {v(rng), v(rng)};
    m.last_force = {v(rng), v(rng)};
    m.t = 0.01 * k;
    m.dt = 0.01;
    m.heading = angle(rng);  // the robot's compass (read by a law that uses_compass())
    m.has_heading = true;
    for (int r = 0; r < 8; ++r) {
      const double a = angle(rng);
      m.ranges.push_back({Eigen::Vector2d(std::cos(a), std::sin(a)), d(rng), r % 2 == 0});
    }
    out.push_back(m);
  }
  return out;
}

// A law's parameters at their defaults (variant 0), or each moved off its default within its
// range (variant 1: zero to 0.2, others by half again, or by a quarter less at the range's end),
// so that every declared key is run at a value of its own.
Params variant(const ParamTable& table, int which) {
  Params p(table);
  if (which == 0) return p;
  for (const auto& spec : table) {
    std::vector<double> v = spec.value;
    for (double& x : v) {
      if (spec.kind == ParamKind::Boolean) {
        x = 1.0 - x;
        continue;
      }
      double up = x == 0.0 ? 0.2 : 1.5 * x;
      if (spec.kind == ParamKind::Integer) up = std::round(up == x ? x + 1.0 : up);
      x = spec.range.contains(up) ? up : (spec.kind == ParamKind::Integer ? x : 0.75 * x);
    }
    p.set(spec.key, v);
  }
  return p;
}

AgentConfig config_with(const std::string& law, const std::string& avoidance, int which) {
  AgentConfig c;
  c.gains.law = law;
  c.gains.params = variant(control_law_table(law), which);
  c.task.heading = Eigen::Vector2d(std::cos(0.5), std::sin(0.5));
  c.avoidance.enabled = !avoidance.empty();
  if (!avoidance.empty()) {
    c.avoidance.law = avoidance;
    c.avoidance.laws[avoidance] = variant(avoidance_law_table(avoidance), which);
  }
  c.avoidance.windup = Windup::Freeze;
  return c;
}

}  // namespace

std::string check_decentralized(const std::string& law, const std::string& avoidance) {
  std::ostringstream failed;
  const auto mine = readings(1, 200), other = readings(2, 200);
  for (const int which : {0, 1}) {
    const char* params = which ? "parameters off their defaults" : "parameters at their defaults";
    const AgentConfig c = config_with(law, avoidance, which);
    TransportAgent alone(c), a(c), b(c);
    std::vector<Eigen::Vector2d> forces;
    for (const auto& m : mine) forces.push_back(alone.act(m));
    std::unique_ptr<TransportAgent> copy;
    int shared = 0, copied = 0, infinite = 0;
    for (std::size_t k = 0; k < mine.size(); ++k) {
      const Eigen::Vector2d u = a.act(mine[k]);
      b.act(other[k]);
      shared += u != forces[k];
      infinite += !u.allFinite();
      if (k == 100) copy = std::make_unique<TransportAgent>(a);
      if (copy && k > 100) copied += copy->act(mine[k]) != forces[k];
    }
    const std::string who = "law " + law + (avoidance.empty() ? "" : ", avoidance " + avoidance) + ", " + params;
    if (shared) failed << who << ": " << shared << " of 200 forces change when another robot is ticked in turn\n";
    if (copied) failed << who << ": a copy made at tick 100 differs from the original at " << copied << " ticks\n";
    if (infinite) failed << who << ": " << infinite << " forces are not finite\n";
  }
  return failed.str();
}

}  // namespace carry::agents
