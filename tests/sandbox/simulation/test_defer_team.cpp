// avoidance.gap.defer on a welded team (agents/gap_law.h): the robots that the payload hides
// the way ahead from track the team's translation, the others lead. On open ground the team
// goes near v_des. The followers hold their estimates; when a robot's assumed grasp put its eye
// inside its assumed box (avoidance.grasp_error), the front corners counted as blind too, the
// whole team deferred and nobody adapted: on open ground the team went at 0.087 to 0.171 m/s
// for v_des = 0.1 by the noise seed. With the leaders adapting: 0.097 to 0.113 (their integral
// corrects the followers' held share slowly, at k_i).

#include <catch2/catch.hpp>

#include <cmath>

#include "sandbox/model/scenario_loader.h"
#include "sandbox/simulation/simulation.h"
#include "test_support.h"

using namespace carry::sandbox;

TEST_CASE("defer: on open ground the team goes near v_des, whatever the noise seed", "[sensors][defer]") {
  for (const int seed : {1, 2, 3, 4}) {
    // trap_defer.yaml's team, sensor, law and filter without its traps: nothing in view.
    Simulation sim(load_scenario(carry::test::source_path("assets/courses/trap_defer.yaml"),
                                 {"course={}", "simulation.duration=60", "simulation.seed=" + std::to_string(seed)}));
    double x10 = NAN;
    while (!sim.finished()) {
      sim.step();
      if (std::isnan(x10) && sim.time() >= 10.0) x10 = sim.state().payload_position.x();
    }
    const double speed = (sim.state().payload_position.x() - x10) / (sim.time() - 10.0);  // along the task's heading
    INFO("seed " << seed << ": " << speed << " m/s over 10-60 s");
    CHECK(std::abs(speed - 0.1) < 0.02);
  }
}
