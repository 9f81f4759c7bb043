// The team's shapes (the payload's box, the robots' discs) are Box2D fixtures only where
// something can touch them or a ray can stop at them (world.h, add_team_fixtures): without
// them the team moves exactly as with them, welded or rigid, and shapes made later (an
// obstacle added, the range ring switched on) are the ones a world built with them has.

#include <catch2/catch.hpp>
#include <Eigen/Geometry>

#include "sandbox/model/scenario_loader.h"
#include "sandbox/simulation/simulation.h"
#include "sandbox/simulation/world.h"
#include "test_support.h"

using namespace carry::sandbox;
using carry::test::source_path;

namespace {

Scenario n6(const std::string& attachment, const std::vector<std::string>& more = {}) {
  std::vector<std::string> o{"simulation.attachment=" + attachment, "simulation.duration=6"};
  o.insert(o.end(), more.begin(), more.end());
  return load_scenario(source_path("assets/scenarios/paper_n6.yaml"), o);
}

}  // namespace

TEST_CASE("sandbox: a team moves bit for bit the same without its shapes in Box2D", "[sandbox][world][fixtures]") {
  const std::string mode = GENERATE("weld", "rigid");
  const Scenario sc = n6(mode);
  Simulation bare(sc), with_discs(sc);
  with_discs.world_mut().add_team_fixtures();
  REQUIRE(bare.world().robot_fixture(0) == nullptr);  // else this compares a world with itself
  REQUIRE(with_discs.world().robot_fixture(0) != nullptr);
  const Eigen::Vector2d start = bare.world().com_position();
  int compared = 0;
  while (!bare.finished()) {
    bare.step();
    with_discs.step();
    const auto& a = bare.world();
    const auto& b = with_discs.world();
    REQUIRE(a.com_position() == b.com_position());
    REQUIRE(a.payload_angle() == b.payload_angle());
    REQUIRE(a.com_velocity() == b.com_velocity());
    for (int i = 0; i < a.robot_count(); ++i) REQUIRE(a.robot_force(i) == b.robot_force(i));
    ++compared;
  }
  CHECK(compared == 3000);
  CHECK((bare.world().com_position() - start).norm() > 0.05);  // it moved (from about 2.5 s on)
}

TEST_CASE("sandbox: an obstacle added to a team without shapes meets the robots' discs", "[sandbox][world][fixtures]") {
  const std::string mode = GENERATE("weld", "rigid");
  // A disc of 0.1 m, 0.15 m out from robot 0's disc along its side's normal: the clearance is
  // measured to that disc, not to the payload's side (the robot's radius farther), as in a
  // world built with it.
  Simulation sim(n6(mode));
  World& w = sim.world_mut();
  REQUIRE(w.robot_fixture(0) == nullptr);
  const Eigen::Vector2d robot = w.robot_position(0);
  const Eigen::Rotation2Dd turn(w.payload_angle());
  const Eigen::Vector2d local = turn.inverse() * (robot - w.payload_position());
  const Eigen::Vector2d half = 0.5 * sim.scenario().payload.size;
  const Eigen::Vector2d side = std::abs(local.x()) / half.x() > std::abs(local.y()) / half.y()
                                   ? Eigen::Vector2d(local.x() > 0 ? 1.0 : -1.0, 0.0)
                                   : Eigen::Vector2d(0.0, local.y() > 0 ? 1.0 : -1.0);
  const Eigen::Vector2d out = turn * side;
  const double r = sim.scenario().robots.radius;
  carry::obstacles::ObstacleDef disc;
  disc.shape = "circle";
  disc.radius = 0.1;
  disc.center = robot + (r + 0.15 + 0.1) * out;
  w.set_obstacles({disc});
  REQUIRE(w.robot_fixture(0) != nullptr);
  CHECK_THAT(w.clearance(), Catch::Matchers::WithinAbs(0.15, 1e-5));

  Scenario from_start = n6(mode);
  from_start.course.obstacles = {disc};
  Simulation built(from_start);
  CHECK(built.world().clearance() == w.clearance());
}

TEST_CASE("sandbox: the range ring switched on in a team reads what a team built with it reads",
          "[sandbox][world][fixtures][sensing]") {
  const std::string mode = GENERATE("weld", "rigid");
  const std::vector<std::string> ring{"sensing={rays: 72, range: 4.0, occlusion: true, noise: 0}"};
  Simulation later(n6(mode));
  Simulation built(n6(mode, ring));
  REQUIRE(built.world().robot_fixture(0) != nullptr);
  later.set_parameters(built.scenario());
  REQUIRE(later.world().robot_fixture(0) != nullptr);
  later.step();
  built.step();
  int stopped_by_team = 0;
  for (int i = 0; i < built.world().robot_count(); ++i) {
    const auto& a = later.measurement(i).ranges;
    const auto& b = built.measurement(i).ranges;
    REQUIRE(a.size() == 72);
    REQUIRE(a.size() == b.size());
    for (std::size_t j = 0; j < a.size(); ++j) {
      REQUIRE(a[j].hit == b[j].hit);
      REQUIRE(a[j].distance == b[j].distance);
      stopped_by_team += a[j].hit ? 1 : 0;  // no obstacles: every hit is the payload or a teammate
    }
  }
  CHECK(stopped_by_team > 0);
}

TEST_CASE("sandbox: shapes made after a welded robot let go leave it out", "[sandbox][world][fixtures]") {
  Simulation sim(n6("weld"));
  World& w = sim.world_mut();
  w.detach_robot(2);
  w.add_team_fixtures();
  for (int i = 0; i < w.robot_count(); ++i) CHECK((w.robot_fixture(i) == nullptr) == (i == 2));
  sim.step();  // and the world steps with them
  CHECK(w.time() > 0.0);
}
