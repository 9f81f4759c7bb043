// The Box2D world's floor friction, eq. (1), against closed-form solutions,
// in both attachment modes (welded robots, and robots as payload fixtures).

#include <catch2/catch.hpp>
#include <cmath>
#include <sstream>

#include "sandbox/simulation/world.h"
#include "test_support.h"

using namespace carry::sandbox;
using carry::test::scenario_from;
using Catch::Matchers::WithinAbs;
using Catch::Matchers::WithinRel;

namespace {

Scenario floor_scenario(const std::string& attachment, double dt, double mu_f, double mu_v,
                        const std::string& motion, double arm = 0.0) {
  std::ostringstream y;
  y << "payload: {" << motion << "}\n"
    << "robots: {count: 4, placement: even}\n"
    << "floor: {mu_f: " << mu_f << ", mu_v: " << mu_v << ", g: 9.81, coulomb_moment_arm: " << arm << "}\n"
    << "simulation: {dt: " << dt << ", duration: 10, attachment: " << attachment << "}\n";
  return scenario_from(y.str());
}

struct Stop {
  double time = -1.0, distance = 0.0;
};

// Coasts from the scenario's initial velocity until the centre of mass stops.
Stop coast(const Scenario& sc) {
  World w(world_def(sc));
  const Eigen::Vector2d x0 = w.com_position();
  const double decel_c = sc.floor.mu_f * sc.floor.g, rate = sc.floor.mu_v / w.total_mass();
  while (w.time() < 5.0) {
    const double t = w.time();
    const Eigen::Vector2d x = w.com_position();
    const double v = w.com_velocity().norm();
    w.step();
    if (w.com_velocity().norm() < 1e-6) {
      // The exact stop lies inside this step: finish it at the deceleration of its start.
      Stop s;
      s.time = t + v / (decel_c + rate * v);
      s.distance = (x - x0).norm() + 0.5 * v * (s.time - t);
      return s;
    }
  }
  return {};
}

}  // namespace

TEST_CASE("sandbox: a coasting payload stops at the closed-form time and distance", "[sandbox][world][friction]") {
  const std::string mode = GENERATE("weld", "rigid");
  const double mu_f = 0.1, mu_v = 0.3, g = 9.81, v0 = 1.0;
  double previous_time_error = 1.0, previous_distance_error = 1.0;
  for (double dt : {0.004, 0.002, 0.001}) {
    const Scenario sc = floor_scenario(mode, dt, mu_f, mu_v, "velocity: [0.8, 0.6]");
    const double m = sc.payload.mass + 4 * sc.robots.mass;
    // m v' = -mu_f m g - mu_v v  =>  t* = (m/mu_v) ln(1 + mu_v v0 / (mu_f m g)),
    // x(t*) = (m v0 - mu_f m g t*) / mu_v.
    const double t_star = m / mu_v * std::log(1.0 + mu_v * v0 / (mu_f * m * g));
    const double d_star = (m * v0 - mu_f * m * g * t_star) / mu_v;
    const Stop s = coast(sc);
    INFO(mode << " dt " << dt << ": stop " << s.time << " s vs " << t_star << ", distance "
              << s.distance << " m vs " << d_star);
    REQUIRE(s.time > 0.0);
    const double te = std::abs(s.time - t_star) / t_star, de = std::abs(s.distance - d_star) / d_star;
    if (dt <= 0.002) {
      CHECK(te < 0.01);
      CHECK(de < 0.01);
    }
    CHECK(te < previous_time_error);
    CHECK(de < previous_distance_error);
    previous_time_error = te;
    previous_distance_error = de;
  }
}

TEST_CASE("sandbox: pure viscous friction decays the speed at rate mu_v/m", "[sandbox][world][friction]") {
  const std::string mode = GENERATE("weld", "rigid");
  const Scenario sc = floor_scenario(mode, 0.002, 0.0, 0.3, "velocity: [0.0, -1.0]");
  World w(world_def(sc));
  const double rate = 0.3 / w.total_mass();
  while (w.time() < 5.0 - 1e-9) {
    w.step();
    REQUIRE_THAT(w.com_velocity().norm(), WithinRel(std::exp(-rate * w.time()), 0.005));
    REQUIRE(std::abs(w.com_velocity().x()) < 1e-6);  // no sideways push
  }
}

TEST_CASE("sandbox: a steady push below mu_f m g moves nothing", "[sandbox][world][friction]") {
  const std::string mode = GENERATE("weld", "rigid");
  const Scenario sc = floor_scenario(mode, 0.002, 0.1, 0.3, "");
  World w(world_def(sc));
  const double limit = 0.1 * w.total_mass() * 9.81;
  const Eigen::Vector2d each = 0.95 * limit / 4 * Eigen::Vector2d(std::cos(0.3), std::sin(0.3));
  for (int i = 0; i < 4; ++i) w.set_robot_force(i, each);
  const Eigen::Vector2d x0 = w.com_position();
  while (w.time() < 10.0) w.step();
  CHECK((w.com_position() - x0).norm() < 1e-5);
  CHECK(w.com_velocity().norm() < 1e-6);
  // ... and the same push just above the limit does move it.
  World w2(world_def(sc));
  for (int i = 0; i < 4; ++i) w2.set_robot_force(i, each * (1.05 / 0.95));
  while (w2.time() < 1.0) w2.step();
  CHECK((w2.com_position() - x0).norm() > 1e-3);
}

TEST_CASE("sandbox: in the paper's mode a spinning payload decays at rate mu_v/m", "[sandbox][world][friction]") {
  const std::string mode = GENERATE("weld", "rigid");
  // Coulomb friction is on, but eq. (1) has no Coulomb moment.
  const Scenario sc = floor_scenario(mode, 0.002, 0.1, 0.3, "angular_velocity: 1.0");
  World w(world_def(sc));
  const double rate = 0.3 / w.total_mass();
  const Eigen::Vector2d x0 = w.com_position();
  while (w.time() < 5.0 - 1e-9) {
    w.step();
    REQUIRE_THAT(w.payload_angular_velocity(), WithinRel(std::exp(-rate * w.time()), 0.005));
  }
  CHECK((w.com_position() - x0).norm() < 1e-3);
}

TEST_CASE("sandbox: with a Coulomb moment arm the spin stops at the closed-form time", "[sandbox][world][friction]") {
  const double arm = 0.3;
  const Scenario sc = floor_scenario("rigid", 0.001, 0.1, 0.3, "angular_velocity: 1.0", arm);
  World w(world_def(sc));
  const double m = w.total_mass(), J = w.total_inertia(), c = 0.3 / m;
  const double Tc = 0.1 * m * 9.81 * arm;
  // J w' = -Tc - c J w  =>  t* = ln(1 + c J w0 / Tc) / c.
  const double t_star = std::log(1.0 + c * J * 1.0 / Tc) / c;
  double stopped = -1.0;
  while (w.time() < 5.0 && stopped < 0) {
    w.step();
    if (std::abs(w.payload_angular_velocity()) < 1e-6) stopped = w.time();
  }
  CHECK_THAT(stopped, WithinRel(t_star, 0.01));
}

TEST_CASE("sandbox: far from the origin and turning slowly the pose in double follows uniform motion",
          "[sandbox][world]") {
  // No friction: the team glides at constant velocity and spin, so the exact motion is
  // x(t) = x(0) + v t, theta(t) = theta(0) + w t. Far from the origin, and turning slowly,
  // Box2D's own float integration could not follow it step by step (h w = 2e-8 rad is
  // below half an ulp of 0.7 rad): the pose is kept in double and Box2D's payload is
  // placed from it after every step.
  const std::string mode = GENERATE("weld", "rigid");
  const double w0 = 1e-5;
  Scenario sc = floor_scenario(mode, 0.002, 0.0, 0.0,
                               "position: [30.0, 20.0], angle: 0.7, velocity: [0.1, 0.0], angular_velocity: 1e-5");
  World w(world_def(sc));
  const Eigen::Vector2d x0 = w.com_position(), v0 = w.com_velocity();
  const double a0 = w.payload_angle();
  for (int k = 0; k < 10000; ++k) w.step();
  const double t = w.time();
  CHECK((w.com_position() - (x0 + v0 * t)).norm() < 1e-6);
  if (mode == "rigid") {
    CHECK_THAT(w.payload_angle(), WithinAbs(a0 + w0 * t, 1e-9));
  } else {
    // The welds' velocity solve works in float on velocities of 0.1 m/s (ulp 7e-9 m/s), in
    // which the rotation's share w r = 5e-6 m/s has about ten bits: the spin drifts by
    // about 1e-4 of itself over the run (docs/model.md), but it is integrated exactly.
    CHECK_THAT(w.payload_angle(), WithinAbs(a0 + w0 * t, 1e-3 * w0 * t));
  }
  // Box2D's body is where the pose says, to float resolution (ulp 6e-8 rad, 2e-6 m), where
  // its own integration would have lost the 0.2 mrad turn.
  const b2Body* payload = w.box2d().GetBodyList();
  while (payload->GetNext()) payload = payload->GetNext();  // created first, listed last
  CHECK_THAT(payload->GetAngle(), WithinAbs(w.payload_angle(), 1e-7));
  CHECK((Eigen::Vector2d(payload->GetPosition().x, payload->GetPosition().y) - w.payload_position()).norm() < 5e-6);
  // ... and the welded robots follow it.
  for (int i = 0; i < w.robot_count(); ++i) CHECK((w.robot_position(i) - w.attachment_position(i)).norm() < 1e-5);
}
