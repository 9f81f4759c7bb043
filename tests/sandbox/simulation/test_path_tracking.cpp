// Eq. (6) per goal line (Simulation::path_tracking), checked against the
// geometry of the route worked out by hand.

#include <catch2/catch.hpp>
#include <cmath>

#include "sandbox/model/scenario_loader.h"
#include "sandbox/simulation/simulation.h"
#include "sandbox/simulation/world.h"
#include "test_support.h"

using namespace carry::sandbox;
using carry::test::source_path;
using Catch::Matchers::WithinAbs;

namespace {

Scenario paper_n6(double duration) {
  return load_scenario(source_path("assets/scenarios/paper_n6.yaml"),
                       {"simulation.duration=" + std::to_string(duration)});
}

Eigen::Vector2d start_com(const Scenario& sc) { return Simulation(sc).initial_com(); }

}  // namespace

TEST_CASE("sandbox: without a route, and with one line along the heading, path errors are eq. (6)") {
  Scenario plain = paper_n6(30.0);
  Scenario one_line = plain;
  const Eigen::Vector2d c0 = start_com(plain);
  const Eigen::Vector2d d(std::cos(plain.task.heading), std::sin(plain.task.heading));
  one_line.task.route = {c0, c0 + 50.0 * d};  // longer than 30 s at v_des

  Simulation a(plain), b(one_line);
  for (int k = 0; k < 15000; ++k) {
    a.step();
    b.step();
    if (k % 1000 != 999) continue;
    const TrackingErrors pa = a.path_tracking(), ta = a.tracking(), pb = b.path_tracking();
    REQUIRE(pa.sigma == ta.sigma);  // no route: the same function
    REQUIRE(pa.s == ta.s);
    // One goal line along the heading is the task itself: the same motion, the same errors.
    CHECK_THAT(pb.sigma.x(), WithinAbs(ta.sigma.x(), 1e-9));
    CHECK_THAT(pb.sigma.y(), WithinAbs(ta.sigma.y(), 1e-9));
    CHECK_THAT(pb.s.x(), WithinAbs(ta.s.x(), 1e-9));
    CHECK_THAT(pb.s.y(), WithinAbs(ta.s.y(), 1e-9));
  }
}

TEST_CASE("sandbox: after a corner, path errors are measured from the next goal line") {
  // East for 1 m, then north for 1 m: a left turn at the corner c0 + (1, 0).
  Scenario sc = paper_n6(40.0);
  sc.task.heading = 0.0;
  const Eigen::Vector2d c0 = start_com(sc);
  const Eigen::Vector2d corner = c0 + Eigen::Vector2d(1.0, 0.0), end = corner + Eigen::Vector2d(0.0, 1.0);
  sc.task.route = {c0, corner, end};
  const double vd = sc.task.v_des;

  Simulation sim(sc);
  bool saw_second_line = false, saw_past_end = false;
  carry::test::run_loop(sim, [&](const Simulation& sim) {
    const std::size_t seg = sim.agents().front().segment();
    const Eigen::Vector2d x = sim.world().com_position(), v = sim.world().com_velocity();
    const TrackingErrors e = sim.path_tracking();
    const double t = sim.world().time();
    if (seg == 0) {
      CHECK_THAT(e.sigma.x(), WithinAbs((x.x() - c0.x()) - vd * t, 1e-9));
      CHECK_THAT(e.sigma.y(), WithinAbs(x.y() - c0.y(), 1e-9));
      CHECK_THAT(e.s.x(), WithinAbs(v.x() - vd, 1e-9));
    } else if (seg == 1) {
      saw_second_line = true;
      // Heading north: along is +y, left of it is -x.
      CHECK_THAT(e.sigma.x(), WithinAbs(1.0 + (x.y() - corner.y()) - std::min(vd * t, 2.0), 1e-9));
      CHECK_THAT(e.sigma.y(), WithinAbs(-(x.x() - corner.x()), 1e-9));
      CHECK_THAT(e.s.x(), WithinAbs(v.y() - vd, 1e-9));
      CHECK_THAT(e.s.y(), WithinAbs(-v.x(), 1e-9));
    } else {
      saw_past_end = true;  // stopping: the last line's frame, target speed 0
      CHECK_THAT(e.sigma.x(), WithinAbs(1.0 + (x.y() - corner.y()) - 2.0, 1e-9));
      CHECK_THAT(e.s.x(), WithinAbs(v.y(), 1e-9));
    }
  });
  CHECK(saw_second_line);
  CHECK(saw_past_end);
}
