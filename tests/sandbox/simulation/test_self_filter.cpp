// A robot's scan through its own team (sensing.occlusion) in the world: with the realistic
// sensor's range noise and grasp error, the uncapped FIRAS force (a point 1 cm off is 10^6 N)
// shows every team hit a robot mistakes for an obstacle. None may be left; an obstacle
// still gives a force once near.

#include <catch2/catch.hpp>

#include "sandbox/model/scenario_loader.h"
#include "sandbox/simulation/simulation.h"
#include "test_support.h"

using namespace carry::sandbox;

namespace {

Scenario realistic_firas(std::vector<std::string> more) {
  std::vector<std::string> o = {
      "sensing={rays: 72, range: 4.0, rate: 20, noise: 0.01, occlusion: true, "
      "heading: {enabled: true, noise_deg: 1.0, bias_deg: 2.0, drift_deg: 0.1}}",
      "avoidance={enabled: true, law: firas, windup: none, grasp_error: 0.05, "
      "firas: {gain: 1.0, influence: 1.5, max_force: 0}}"};
  o.insert(o.end(), more.begin(), more.end());
  return load_scenario(carry::test::source_path("assets/scenarios/paper_n6.yaml"), o);
}

// The largest avoidance force of any robot over the run, and the first time one was non-zero.
std::pair<double, double> largest_repulsion(const Scenario& s) {
  Simulation sim(s);
  double most = 0.0, first = -1.0;
  while (!sim.finished()) {
    sim.step();
    for (const auto& a : sim.agents()) {
      const double f = a.repulsion().norm();
      if (f > 0.0 && first < 0.0) first = sim.time();
      most = std::max(most, f);
    }
  }
  return {most, first};
}

}  // namespace

TEST_CASE("self filter: no robot takes its own team for an obstacle, on several seeds", "[sensors][silhouette]") {
  for (int seed : {1, 2, 3, 4}) {
    INFO("seed " << seed);
    const auto [most, first] =
        largest_repulsion(realistic_firas({"simulation.duration=20", "simulation.seed=" + std::to_string(seed)}));
    CHECK(most == 0.0);
    CHECK(first < 0.0);
  }
}

TEST_CASE("self filter: an obstacle ahead is still felt once within the influence distance", "[sensors][silhouette]") {
  const Scenario s = realistic_firas(
      {"simulation.duration=20", "course={obstacles: [{type: circle, center: [3.5, 0.0], radius: 0.3}]}"});
  const auto [most, first] = largest_repulsion(s);
  CHECK(most > 0.0);
  // paper_n6 moves along +x at up to 0.1 m/s; its front robot (x = 1.0) is 2.2 m from the
  // disc's edge (x = 3.2): within the 1.5 m influence after 0.7 m, some 7 s and more.
  CHECK(first > 6.0);
  CHECK(first < 15.0);
}
