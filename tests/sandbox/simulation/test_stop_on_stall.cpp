// simulation.stop_on_stall: a team pushed against a wall (no avoidance) ends its run once it
// has been still that long. The still time is found here from the speeds the test records
// (not from the summary), and the stopped run is the full run cut there.

#include <catch2/catch.hpp>

#include <vector>

#include "sandbox/model/input_error.h"
#include "sandbox/simulation/simulation.h"
#include "sandbox/simulation/world.h"
#include "test_support.h"

using namespace carry::sandbox;

namespace {

const char* kWall = R"(
task: {v_des: 0.1, heading_deg: 0}
course:
  obstacles:
    - {type: box, center: [3.0, 0.0], size: [0.4, 6.0]}
simulation: {dt: 0.002, duration: 120, seed: 1}
)";

struct Trace {
  std::vector<double> t, speed, x;
};

Trace run(const Scenario& s) {
  Simulation sim(s);
  Trace tr;
  carry::test::run_loop(sim, [&](const Simulation& m) {
    tr.t.push_back(m.world().time());
    tr.speed.push_back(m.world().com_velocity().norm());
    tr.x.push_back(m.world().com_position().x());
  });
  return tr;
}

}  // namespace

TEST_CASE("simulation: stop_on_stall ends a run still that long, the full run cut there",
          "[simulation][stall]") {
  Scenario full = carry::test::scenario_from(kWall);
  const Trace a = run(full);
  REQUIRE(a.t.back() == Approx(120.0));
  // Still from the last step at which the speed was at least 10 % of v_des.
  double moving = 0.0;
  for (std::size_t k = 0; k < a.t.size(); ++k)
    if (a.speed[k] >= 0.1 * 0.1) moving = a.t[k];
  REQUIRE(moving > 10.0);   // it reached the wall and pushed
  REQUIRE(moving < 90.0);   // and stays still long before the end

  Scenario stopping = full;
  stopping.simulation.stop_on_stall = 25.0;
  const Trace b = run(stopping);
  CHECK(b.t.back() == Approx(moving + 25.0).margin(0.0021));
  for (std::size_t k = 0; k < b.t.size(); ++k) {
    INFO("step " << k);
    REQUIRE(b.x[k] == a.x[k]);
  }
  // Under the summary's stall time is refused: it could end a run that the summary would
  // not call stalled.
  std::string short_stop = kWall;
  short_stop.replace(short_stop.find("seed: 1}"), 8, "seed: 1, stop_on_stall: 5}");
  CHECK_THROWS_AS(carry::test::scenario_from(short_stop), InputError);
}
