// avoidance.safety on a welded team (agents/safety_filter.h): paper_n6 driven at a wall
// across its path (assets/courses/wall.yaml), every robot seeing it (the ideal ring: no
// occlusion, exact compass and grasp) and no avoidance force to speak of (FIRAS at 1e-9). With the filter the team stops
// at the margin, by hand from the footprint's corners, and slides along the wall; without
// it, it runs into the wall.

#include <catch2/catch.hpp>

#include <cmath>
#include <string>
#include <utility>
#include <vector>

#include "sandbox/model/scenario_loader.h"
#include "sandbox/simulation/simulation.h"
#include "test_support.h"

using namespace carry::sandbox;

namespace {

constexpr double kFace = 3.8;  // the wall's face: a 0.4 m box centred at x = 4
constexpr double kMargin = 0.1, kRobotRadius = 0.04;

// assets/courses/wall.yaml with the ideal ring: through the team, exact compass and grasp;
// `more` overrides after these.
Scenario wall_ahead(bool safety, const std::vector<std::string>& more = {}) {
  std::vector<std::string> overrides = {
      "sensing={rays: 144, range: 8.0, rate: 20, noise: 0.0, occlusion: false, "
      "heading: {enabled: true, noise_deg: 0.0, bias_deg: 0.0, drift_deg: 0.0}}",
      "avoidance.grasp_error=0", std::string("avoidance.safety.enabled=") + (safety ? "true" : "false")};
  overrides.insert(overrides.end(), more.begin(), more.end());
  return load_scenario(carry::test::source_path("assets/courses/wall.yaml"), overrides);
}

// The footprint's least clearance from the wall's face: the payload's corners and the robots' discs.
double clearance(const SimulationState& s, const Eigen::Vector2d& half) {
  double least = INFINITY;
  const double c = std::cos(s.payload_angle), sn = std::sin(s.payload_angle);
  for (const double sx : {-1.0, 1.0})
    for (const double sy : {-1.0, 1.0})
      least = std::min(least, kFace - (s.payload_position.x() + c * sx * half.x() - sn * sy * half.y()));
  for (const auto& r : s.robots) least = std::min(least, kFace - r.position.x() - kRobotRadius);
  return least;
}

// Runs sim to its end: the footprint's least clearance from the wall's face on the way.
double least_clearance_to_end(Simulation& sim) {
  const Eigen::Vector2d half = 0.5 * Eigen::Vector2d(2.0, 0.8944);
  double least = INFINITY;
  while (!sim.finished()) {
    sim.step();
    least = std::min(least, clearance(sim.state(), half));
  }
  return least;
}

}  // namespace

TEST_CASE("safety filter: a team driven at a wall stops at the margin and slides along it", "[sensors][safety]") {
  Simulation sim(wall_ahead(true));
  const double least = least_clearance_to_end(sim);
  const auto end = sim.state();
  CHECK(end.contacts == 0);
  // The front robots' rays bind at the margin from the box; their discs stick out of it by
  // their radius. The filter closes the gap as e^{-t} (rate 1/s) and the team lags its command:
  // at most a few millimetres more.
  CHECK(least >= kMargin - kRobotRadius - 0.005);
  CHECK(least <= kMargin + 0.02);  // it did come up to the wall
  // Stopped towards the wall, still moving along it (the goal line runs up at an angle).
  CHECK(std::abs(end.com_velocity.x()) < 0.003);
  CHECK(end.com_velocity.y() > 0.02);
}

TEST_CASE("safety filter: without it the same team runs into the wall", "[sensors][safety]") {
  Simulation sim(wall_ahead(false));
  while (!sim.finished()) sim.step();
  CHECK(sim.state().contacts > 0);
}

// Two robots that push on regardless (failed to a constant 3 N each towards the wall: the
// blind teammates of an occluded team, or wound-up ones) against four that see the wall and
// brake (brake 5 N s/m). The proportional brake gives way to the 6 N: a breach velocity it
// could hold that with would need 0.3 m/s. With brake_integral k each seeing robot's brake
// grows with the breach's integral, like a spring of stiffness k on how far the team has gone
// past the safe motion; four such springs hold the push within F / 4k (by hand: 6 N / 200 N/m
// = 3 cm) of the margin, less the robots' radius by which their discs stick out of the box.
// The integral keeps growing while the team rests inside the margin, so it does not stay there.
TEST_CASE("safety filter: the brake's integral holds a push the team's other robots keep up", "[sensors][safety]") {
  const auto pushed = [](double k) {
    Simulation sim(wall_ahead(true, {"avoidance.safety.brake=5", "avoidance.safety.brake_integral=" + std::to_string(k),
                                     "robots.failures=[{robots: [1, 6], time: 0, mode: constant, force: [3.0, 0]}]"}));
    const double least = least_clearance_to_end(sim);
    return std::make_pair(sim.state().contacts, least);
  };
  const auto [contacts_p, least_p] = pushed(0.0);
  INFO("proportional brake alone: least clearance " << least_p);
  CHECK(contacts_p > 0);
  const double k = 50.0, push = 6.0, seeing = 4.0;
  const auto [contacts_pi, least_pi] = pushed(k);
  INFO("with the integral: least clearance " << least_pi);
  CHECK(contacts_pi == 0);
  CHECK(least_pi >= kMargin - kRobotRadius - push / (seeing * k));
}

// The same two robots failed in open floor (the wall taken away), from the start: the burst of
// a team whose estimates wound up while it stood. Without a limit the team is soon far faster
// than v_des, until the four others' estimates take the push up. With speed_limit 2 each of
// them brakes the part of its own speed beyond 2 v_des like a breach: the proportional brake
// alone would hold the push within 6 N / (4 x 5 N s/m) = 0.3 m/s of that (by hand), and the
// integral only adds to it while the speed is over. Once the estimates have taken the push up
// the limit no longer binds: the team ends at v_des either way.
TEST_CASE("safety filter: the speed limit holds a burst to near the limit", "[sensors][safety]") {
  const double v_des = 0.1, limit = 2.0, push = 6.0, braking = 4.0, brake = 5.0;
  const auto peak_and_end = [&](double speed_limit) {
    Simulation sim(wall_ahead(true, {"course.obstacles=[]", "simulation.duration=40", "avoidance.safety.brake=5",
                                     "avoidance.safety.brake_integral=500",
                                     "avoidance.safety.speed_limit=" + std::to_string(speed_limit),
                                     "robots.failures=[{robots: [1, 6], time: 0, mode: constant, "
                                     "force: [2.598, 1.5]}]"}));  // 3 N each along the heading
    double peak = 0.0;
    while (!sim.finished()) {
      sim.step();
      peak = std::max(peak, sim.state().com_velocity.norm());
    }
    return std::make_pair(peak, sim.state().com_velocity.norm());
  };
  const auto [peak_free, end_free] = peak_and_end(0.0);
  const auto [peak_limited, end_limited] = peak_and_end(limit);
  INFO("peak speed without the limit " << peak_free << " m/s, with it " << peak_limited << " m/s");
  CHECK(peak_free > 10.0 * v_des);
  CHECK(peak_limited <= limit * v_des + push / (braking * brake));
  CHECK(peak_limited > limit * v_des);  // it did bind
  CHECK(end_free == Approx(v_des).epsilon(0.01));
  CHECK(end_limited == Approx(v_des).epsilon(0.01));
}

// The course as shipped: the realistic ring (occluded, noisy), the compass's errors and the
// grasp known to 5 %, so the wall is drawn inside the box of the robots nearest it. Those hits
// are obstacles, not the team (safety_filter.h); when the filter skipped them the team touched
// the wall 182 times.
TEST_CASE("safety filter: with the realistic sensor and a rough grasp the team does not touch the wall",
          "[sensors][safety]") {
  Simulation sim(load_scenario(carry::test::source_path("assets/courses/wall.yaml")));
  const Eigen::Vector2d half = 0.5 * Eigen::Vector2d(2.0, 0.8944);
  double least = INFINITY, y_at_wall = NAN;
  while (!sim.finished()) {
    sim.step();
    least = std::min(least, clearance(sim.state(), half));
    if (std::isnan(y_at_wall) && least < 2.0 * kMargin) y_at_wall = sim.state().payload_position.y();
  }
  CHECK(sim.state().contacts == 0);
  CHECK(least > 0.0);
  CHECK(least < kMargin);  // it came up to the wall: the margin is not kept (the hidden robots push)
  // and slid along it, up the goal line's side
  CHECK(sim.state().payload_position.y() - y_at_wall > 1.0);
}
