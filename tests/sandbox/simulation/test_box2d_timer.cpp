// Box2D's profile clock (sandbox/simulation/box2d_timer.h): off in a program that links
// carry, so that b2World::Step reads no clock; on, in milliseconds, with CARRY_BOX2D_PROFILE
// (tests/CMakeLists.txt runs this case again with it set).

#include <catch2/catch.hpp>
#include <chrono>

#include "sandbox/simulation/box2d_timer.h"
#include "sandbox/simulation/world.h"
#include "test_support.h"

using namespace carry::sandbox;

TEST_CASE("Box2D's step times itself only when CARRY_BOX2D_PROFILE asks for it", "[world][box2d_timer]") {
  World w(world_def(carry::test::scenario_from("robots: {count: 20, placement: even}\n")));
  b2World& b2 = w.box2d();
  // The sum of the steps' own times: Box2D's timer (microsecond clock) gives more than 0 ms
  // over 4000 steps of a 21-body world, which take milliseconds.
  double step_ms = 0.0, solve_ms = 0.0;
  const auto t0 = std::chrono::steady_clock::now();
  for (int k = 0; k < 4000; ++k) {
    b2.Step(0.002f, 8, 3);
    step_ms += b2.GetProfile().step;
    solve_ms += b2.GetProfile().solve;
  }
  const double wall_ms = std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - t0).count();
  INFO("steps timed " << step_ms << " ms of " << wall_ms << " ms");
  if (detail::box2d_profile_timed()) {
    CHECK(step_ms > 0.0);
    CHECK(step_ms <= wall_ms + 1.0);  // milliseconds, not microseconds
    CHECK(solve_ms <= step_ms + 1.0);
  } else {
    CHECK(step_ms == 0.0);
    CHECK(solve_ms == 0.0);
  }
}
