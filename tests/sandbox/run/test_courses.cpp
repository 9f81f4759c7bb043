// The obstacle courses end to end: the repulsive term against none.

#include <catch2/catch.hpp>

#include "sandbox/model/scenario_loader.h"
#include "sandbox/recording/summary.h"
#include "sandbox/simulation/simulation.h"
#include "sandbox/simulation/world.h"
#include "test_support.h"

using namespace carry::sandbox;
using carry::test::source_path;

namespace {

struct Pass {
  long long contacts = 0;
  double clearance = 0.0, goal_time = -1.0;
};

Pass run(const std::string& course, const std::vector<std::string>& overrides = {}) {
  Simulation sim(load_scenario(source_path("assets/courses/" + course + ".yaml"), overrides));
  double clearance = 1e9;
  carry::test::run_loop(sim, [&](const Simulation& s) { clearance = std::min(clearance, s.world().clearance()); });
  return {sim.world().contact_count(), clearance, sim.goal_time()};
}

}  // namespace

TEST_CASE("courses: on the Fig. 9-like course the repulsive term avoids every contact", "[courses][slow]") {
  const Pass with = run("fig9");
  const Pass without = run("fig9", {"avoidance.enabled=false"});
  INFO("with: " << with.contacts << " contacts, clearance " << with.clearance << " m, goal at " << with.goal_time
                << " s; without: " << without.contacts << " contacts");
  CHECK(with.contacts == 0);
  CHECK(with.clearance > 0.0);
  CHECK(with.goal_time > 0.0);
  CHECK(without.contacts > 0);
  CHECK(without.clearance == 0.0);
}

TEST_CASE("courses: the gap course's goal is reached by local avoidance alone with an 8 m sensor", "[courses][slow]") {
  // No map and no plan: the gap law with each robot's compass and an 8 m sensor. It goes
  // round the wall's end, not through the opening (FIRAS and the gap law with the
  // shipped 2 m or a 4 m sensor stop in front of the wall).
  const Pass compass = run("gap_compass");
  INFO("compass: " << compass.contacts << " contacts, clearance " << compass.clearance << " m, goal at "
                   << compass.goal_time << " s");
  CHECK(compass.goal_time > 0.0);
  CHECK(compass.contacts == 0);
  CHECK(compass.clearance > 0.05);
}

TEST_CASE("courses: the escape law backs out of the trap the compass gap law stalls in", "[courses][slow]") {
  // trap_escape.yaml: the trap family's seed 4 with the ideal ring. The gap law stalls in the
  // first trap (the run stops after 30 s still); the escape law backs off, goes round and
  // reaches the goal without a contact.
  const Pass escape = run("trap_escape");
  const Pass gap = run("trap_escape", {"avoidance.law=gap", "avoidance.gap={lookahead: 4.5, heading_hold: 0.6}"});
  INFO("escape: " << escape.contacts << " contacts, clearance " << escape.clearance << " m, goal at "
                  << escape.goal_time << " s; gap: goal at " << gap.goal_time << " s");
  CHECK(escape.goal_time > 0.0);
  CHECK(escape.contacts == 0);
  CHECK(escape.clearance > 0.0);
  CHECK(gap.goal_time < 0.0);
}

TEST_CASE("courses: the gap course is passed through its opening with the realistic sensor", "[courses][slow]") {
  // gap_defer.yaml: noise seed 6 of the gap course, the compass gap law with defer in the
  // safety filter. The payload's centre crosses the wall's line (x = 12 m) inside the
  // opening: the team (0.97 m wide) fits between y = -0.45 and 0.85 only with its centre
  // between 0.035 and 0.365. The compass gap law alone (gap.yaml) is stopped at the wall.
  Simulation sim(load_scenario(source_path("assets/courses/gap_defer.yaml")));
  double y_at_wall = 1e9, clearance = 1e9;
  carry::test::run_loop(sim, [&](const Simulation& s) {
    clearance = std::min(clearance, s.world().clearance());
    if (y_at_wall == 1e9 && s.world().payload_position().x() > 12.0) y_at_wall = s.world().payload_position().y();
  });
  const Pass alone = run("gap");
  INFO("defer: y at the wall " << y_at_wall << " m, " << sim.world().contact_count() << " contacts, clearance "
                               << clearance << " m, goal at " << sim.goal_time() << " s; gap alone: goal at "
                               << alone.goal_time << " s, " << alone.contacts << " contacts");
  CHECK(y_at_wall > 0.035);
  CHECK(y_at_wall < 0.365);
  CHECK(sim.world().contact_count() == 0);
  CHECK(clearance > 0.0);
  CHECK(sim.goal_time() > 0.0);
  CHECK(alone.goal_time < 0.0);
}

TEST_CASE("courses: the trap course is passed by local sensing alone with the realistic sensor", "[courses][slow]") {
  // trap_defer.yaml: the trap family's seed 1, the compass gap law with defer and slide in the
  // safety filter. The team enters the first trap's mouth, slides out and goes round both
  // traps; without slide it stands inside the first one, and the compass gap law alone
  // (trap.yaml) runs into it.
  const Pass slide = run("trap_defer");
  const Pass stands = run("trap_defer", {"avoidance.gap.slide=0"});
  INFO("slide: " << slide.contacts << " contacts, clearance " << slide.clearance << " m, goal at " << slide.goal_time
                 << " s; without: goal at " << stands.goal_time << " s");
  CHECK(slide.goal_time > 0.0);
  CHECK(slide.contacts == 0);
  CHECK(slide.clearance > 0.1);
  CHECK(stands.goal_time < 0.0);
}

TEST_CASE("courses: the map law plans out of a trap that the compass gap law stands in", "[courses][slow]") {
  // trap_map.yaml: the trap family's seed 18, the map law with the realistic sensor. The team
  // stands inside the first U; its robots plan back out of the mouth and round both traps from
  // what each has seen. The compass gap law with the same keys stands in the U until the run
  // ends at its 30 s stall.
  const Pass map = run("trap_map");
  Simulation gap(load_scenario(source_path("assets/courses/trap_map.yaml"),
                               {"avoidance.law=gap",
                                "avoidance.gap={lookahead: 4.5, heading_hold: 0.6, defer: 0.8, slide: 0.5, agree: 1.5}"}));
  carry::test::run_loop(gap, [](const Simulation&) {});
  INFO("map: " << map.contacts << " contacts, clearance " << map.clearance << " m, goal at " << map.goal_time
               << " s; gap: goal at " << gap.goal_time() << " s, stopped still at " << gap.world().time() << " s");
  CHECK(map.goal_time > 0.0);
  CHECK(map.contacts == 0);
  CHECK(map.clearance > 0.05);
  CHECK(gap.goal_time() < 0.0);
  CHECK(gap.world().time() < 400.0 - 30.0);  // ended before the duration: still for 30 s
}
