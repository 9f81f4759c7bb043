#pragma once
// What the tests of robots and floors beyond the paper's assumptions share: a shipped
// scenario with overrides, a run to its end with what the tests read of it, and the check
// against the reduced model (reduced_model.h), the second integrator of the same rules.

#include <catch2/catch.hpp>
#include <cmath>
#include <functional>
#include <string>
#include <vector>

#include "sandbox/model/scenario_loader.h"
#include "sandbox/recording/summary.h"
#include "sandbox/simulation/reduced_model.h"
#include "sandbox/simulation/simulation.h"
#include "sandbox/simulation/world.h"
#include "test_support.h"

namespace carry::test::realistic {

using namespace carry::sandbox;

inline constexpr double kDeg = 180.0 / M_PI;

inline Scenario shipped(const std::string& name, const std::vector<std::string>& overrides = {}) {
  return load_scenario(source_path("assets/scenarios/" + name + ".yaml"), overrides);
}

struct Trace {
  double min_speed = INFINITY;            // over the window asked for
  double rotation_deg = 0.0, drift = 0.0;  // at the end
  Eigen::Vector2d velocity = Eigen::Vector2d::Zero();
  Summary summary;
};

// Runs sim to its end; the minimum speed is taken over [from, to].
inline Trace run(const Scenario& sc, double from = 0.0, double to = 0.0,
                 const std::function<void(const Simulation&)>& each = {}) {
  Simulation sim(sc);
  SummaryRecorder rec;
  Trace tr;
  const RunInfo info = carry::test::run_loop(sim, [&](const Simulation& s) {
    rec.step(s);
    const double t = s.world().time();
    if (t >= from && t <= to) tr.min_speed = std::min(tr.min_speed, s.world().com_velocity().norm());
    if (each) each(s);
  });
  rec.end(sim, info);
  tr.summary = rec.summary(sim, info);
  tr.rotation_deg = (sim.world().payload_angle() - sim.initial_angle()) * kDeg;
  tr.drift = sim.tracking().sigma.y();
  tr.velocity = sim.world().com_velocity();
  return tr;
}

inline void check_reduced_model(const Scenario& sc, const Trace& world, double degrees, double metres, double speed) {
  ReducedModel m(sc);
  while (!m.finished()) m.step();
  const double rot = (m.angle() - sc.payload.angle) * kDeg;
  INFO("rotation " << world.rotation_deg << " vs " << rot << " deg, drift " << world.drift << " vs "
                   << m.sigma().y() << " m, velocity " << world.velocity.transpose() << " vs "
                   << m.velocity().transpose());
  CHECK(std::abs(world.rotation_deg - rot) < degrees);
  CHECK(std::abs(world.drift - m.sigma().y()) < metres);
  CHECK((world.velocity - m.velocity()).norm() < speed);
}

}  // namespace carry::test::realistic
