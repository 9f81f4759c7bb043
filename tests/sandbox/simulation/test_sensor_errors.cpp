// The sensors with a real sensor's errors (sensing.heading noise, bias and drift, the ring's
// rate, width and occlusion, the grasp a robot assumes), each checked against what its keys
// say: spreads over many robots' streams against the key, a random walk's variance growing
// as t, held scans at the scanner's period, a narrow ring's directions, rays stopped at the
// payload at once and at a teammate's disc where the ray meets the circle (by hand).

#include <catch2/catch.hpp>

#include <Eigen/Geometry>

#include <cmath>
#include <map>
#include <set>

#include "obstacles/range_sensor.h"
#include "sandbox/model/input_error.h"
#include "sandbox/model/scenario_loader.h"
#include "sandbox/simulation/sensor.h"
#include "sandbox/simulation/simulation.h"
#include "sandbox/simulation/world.h"
#include "test_support.h"

using namespace carry::sandbox;
using carry::agents::Measurement;

namespace {

constexpr double kDeg = M_PI / 180.0;

Scenario paper(const std::vector<std::string>& overrides) {
  return load_scenario(carry::test::source_path("assets/scenarios/paper_n6.yaml"), overrides);
}

// Sample mean and standard deviation.
std::pair<double, double> spread(const std::vector<double>& x) {
  double m = 0.0, v = 0.0;
  for (double a : x) m += a;
  m /= x.size();
  for (double a : x) v += (a - m) * (a - m);
  return {m, std::sqrt(v / (x.size() - 1))};
}

// Robot 0's heading sensor of the scenario with seed k, for k = 1..n: n independent compasses.
std::vector<std::unique_ptr<Sensor>> compasses(Scenario s, int n) {
  std::vector<std::unique_ptr<Sensor>> out;
  for (int k = 1; k <= n; ++k) {
    s.simulation.seed = k;
    out.push_back(std::move(make_sensors(s, 0)[1]));  // velocity, heading, range_scan
  }
  return out;
}

}  // namespace

TEST_CASE("sensors: the compass's noise, bias and drift have the spreads their keys give", "[sensors][errors]") {
  const int n = 400;
  SECTION("bias: one draw per robot, spread bias_deg") {
    const Scenario s = paper({"sensing.heading={bias_deg: 3}", "simulation.duration=10"});
    World w(world_def(s));
    std::vector<double> err;
    for (auto& c : compasses(s, n)) {
      Measurement m;
      c->read(w, 0, m);
      Measurement again;
      c->read(w, 0, again);
      CHECK(again.heading == m.heading);  // no noise, no drift: the same offset each time
      err.push_back((m.heading - w.robot_heading(0)) / kDeg);
    }
    const auto [mean, sd] = spread(err);
    CHECK(std::abs(mean) < 3.0 * 3.0 / std::sqrt(n));
    CHECK(sd == Approx(3.0).epsilon(0.12));
  }
  SECTION("noise: fresh each reading, spread noise_deg, about the truth") {
    const Scenario s = paper({"sensing.heading={noise_deg: 2}", "simulation.duration=10"});
    World w(world_def(s));
    auto c = std::move(compasses(s, 1)[0]);
    std::vector<double> err;
    for (int k = 0; k < 4000; ++k) {
      Measurement m;
      c->read(w, 0, m);
      err.push_back((m.heading - w.robot_heading(0)) / kDeg);
    }
    const auto [mean, sd] = spread(err);
    CHECK(std::abs(mean) < 3.0 * 2.0 / std::sqrt(4000.0));
    CHECK(sd == Approx(2.0).epsilon(0.05));
  }
  SECTION("drift: a random walk, its spread drift_deg sqrt(t)") {
    const Scenario s = paper({"sensing.heading={drift_deg: 0.4}", "simulation.duration=30"});
    World w(world_def(s));
    auto cs = compasses(s, n);
    std::map<int, std::vector<double>> at;  // [s] -> errors of every compass
    for (int step = 1; step <= 12500; ++step) {  // 25 s
      w.step();
      if (step % 25 != 0) continue;  // read at 20 Hz, as a controller might
      for (auto& c : cs) {
        Measurement m;
        c->read(w, 0, m);
        const int t = static_cast<int>(std::lround(w.time() * 100));
        if (t == 625 || t == 2500) at[t].push_back((m.heading - w.robot_heading(0)) / kDeg);
      }
    }
    REQUIRE(at[625].size() == std::size_t(n));
    CHECK(spread(at[625]).second == Approx(0.4 * 2.5).epsilon(0.12));
    CHECK(spread(at[2500]).second == Approx(0.4 * 5.0).epsilon(0.12));
  }
}

TEST_CASE("sensors: the ring turns with the robot, the robot is given it turned by its compass's error, the distances are the ring's",
          "[sensors][errors]") {
  const Scenario s = load_scenario(carry::test::source_path("assets/courses/clutter.yaml"),
                                   {"sensing.heading={bias_deg: 5}", "sensing.occlusion=false", "sensing.rate=0",
                                    "simulation.duration=20"});
  Simulation sim(s);
  for (int k = 0; k < 1000; ++k) sim.step();
  const World& w = sim.world();
  for (int i = 0; i < w.robot_count(); ++i) {
    Measurement m;
    for (const auto& sensor : make_sensors(s, i)) sensor->read(w, i, m);
    const double err = m.heading - w.robot_heading(i);
    CHECK(std::abs(err) > 0.0);
    carry::obstacles::RangeSensor ring(s.sensing.sensor, carry::obstacles::substream(s.simulation.seed, 1000 + i));
    std::vector<carry::obstacles::RangeRay> rays;
    ring.sense(w.box2d(), w.robot_position(i), rays, w.robot_heading(i));  // the ring turns with the robot
    REQUIRE(m.ranges.size() == rays.size());
    // Ray 0 along the robot's heading as its compass gives it.
    CHECK((m.ranges[0].direction - Eigen::Vector2d(std::cos(m.heading), std::sin(m.heading))).norm() < 1e-9);
    for (std::size_t j = 0; j < rays.size(); ++j) {
      const Eigen::Vector2d turned = Eigen::Rotation2Dd(err) * rays[j].direction;
      CHECK((m.ranges[j].direction - turned).norm() < 1e-12);
      CHECK(m.ranges[j].distance == rays[j].distance);
    }
  }
}

TEST_CASE("sensors: at sensing.rate the scan is held between scans, its age growing to the period",
          "[sensors][errors]") {
  const Scenario s = load_scenario(carry::test::source_path("assets/courses/clutter.yaml"),
                                   {"sensing.rate=20", "simulation.duration=20"});
  World w(world_def(s));
  auto scan = std::move(make_sensors(s, 0)[2]);
  std::vector<double> scan_times;
  double max_age = 0.0;
  Measurement kept;  // one robot's, from tick to tick, as the simulation keeps it
  std::vector<carry::agents::RangeReading> last;
  for (int step = 0; step < 1000; ++step) {  // 2 s at every 2 ms step
    Measurement m;
    scan->read(w, 0, m);
    scan->read(w, 0, kept);
    if (m.range_age == 0.0) scan_times.push_back(w.time()), last = m.ranges;
    max_age = std::max(max_age, m.range_age);
    // Held: a fresh Measurement and the kept one read the same scan at every tick.
    REQUIRE(m.ranges.size() == last.size());
    REQUIRE(kept.ranges.size() == last.size());
    for (std::size_t j = 0; j < last.size(); ++j)
      REQUIRE((m.ranges[j].distance == last[j].distance && kept.ranges[j].distance == last[j].distance &&
               kept.ranges[j].hit == last[j].hit && kept.ranges[j].direction == last[j].direction));
    w.step();
  }
  REQUIRE(scan_times.size() == 40);  // 2 s at 20 Hz
  for (std::size_t k = 0; k < scan_times.size(); ++k) CHECK(scan_times[k] == Approx(0.05 * k).margin(1e-9));
  CHECK(max_age == Approx(0.048).margin(1e-9));  // the last step before the next scan
}

TEST_CASE("sensors: a narrow ring looks outward from the payload's centre through the robot", "[sensors][errors]") {
  const Scenario s = paper({"sensing={rays: 9, range: 4, fov_deg: 90}", "simulation.duration=10"});
  World w(world_def(s));
  for (int i = 0; i < w.robot_count(); ++i) {
    auto scan = std::move(make_sensors(s, i)[2]);
    Measurement m;
    scan->read(w, i, m);
    REQUIRE(m.ranges.size() == 9);
    const Eigen::Vector2d out = (w.robot_position(i) - w.payload_position()).normalized();
    for (std::size_t j = 0; j < 9; ++j) {  // rays mid-cell: -40, -30, ..., 40 degrees from outward
      const double off = std::atan2(out.x() * m.ranges[j].direction.y() - out.y() * m.ranges[j].direction.x(),
                                    out.dot(m.ranges[j].direction));
      CHECK(off / kDeg == Approx(-40.0 + 10.0 * j).margin(1e-9));
    }
  }
}

TEST_CASE("sensors: with occlusion rays stop where they meet the payload's box or a teammate's disc, by hand",
          "[sensors][errors]") {
  const Scenario s = paper({"sensing={rays: 360, range: 4, occlusion: true}", "simulation.duration=10"});
  World w(world_def(s));
  const double radius = s.robots.radius;
  int at_teammates = 0;
  for (int i = 0; i < w.robot_count(); ++i) {
    auto scan = std::move(make_sensors(s, i)[2]);
    Measurement m;
    scan->read(w, i, m);
    // The ring is mounted 1 cm outward of the robot's centre (which is on the payload's edge).
    const Eigen::Vector2d c0 = w.payload_position(), half = 0.5 * s.payload.size;  // angle 0 at the start
    const Eigen::Vector2d p = w.robot_position(i) + 0.01 * (w.robot_position(i) - c0).normalized();
    int into_payload = 0;
    for (const auto& r : m.ranges) {
      // Where the ray first meets the payload's box (slabs) or a teammate's disc, by hand.
      double enter = -INFINITY, leave = INFINITY;
      for (int k = 0; k < 2; ++k) {
        if (std::abs(r.direction(k)) < 1e-12) {
          if (std::abs(p(k) - c0(k)) > half(k)) enter = INFINITY;
          continue;
        }
        const double a = (c0(k) - half(k) - p(k)) / r.direction(k), b = (c0(k) + half(k) - p(k)) / r.direction(k);
        enter = std::max(enter, std::min(a, b));
        leave = std::min(leave, std::max(a, b));
      }
      const double box = enter <= leave && enter >= 0.0 ? enter : INFINITY;
      double disc = INFINITY;
      for (int j = 0; j < w.robot_count(); ++j) {
        if (j == i) continue;
        const Eigen::Vector2d c = w.robot_position(j) - p;
        const double along = c.dot(r.direction), miss2 = c.squaredNorm() - along * along;
        if (along > 0.0 && miss2 < radius * radius) disc = std::min(disc, along - std::sqrt(radius * radius - miss2));
      }
      const double expect = std::min(box, disc);
      if (!(expect < 4.0)) {
        CHECK_FALSE(r.hit);
        continue;
      }
      CHECK(r.hit);
      CHECK(r.distance == Approx(expect).margin(2e-3));  // float geometry
      (box < disc ? into_payload : at_teammates) += 1;
    }
    CHECK(into_payload > 0);  // every robot's ring is stopped by the payload it sits on
  }
  CHECK(at_teammates > 5);  // and some rays by teammates (each disc a few degrees wide), around the edges
  // Without occlusion the same ring sees nothing: no obstacle in the paper's scenario.
  const Scenario open = paper({"sensing={rays: 360, range: 4, occlusion: false}", "simulation.duration=10"});
  for (int i = 0; i < w.robot_count(); ++i) {
    auto scan = std::move(make_sensors(open, i)[2]);
    Measurement m;
    scan->read(w, i, m);
    for (const auto& r : m.ranges) CHECK_FALSE(r.hit);
  }
}

TEST_CASE("sensors: a robot whose scan sees its own team does not steer away from it", "[sensors][errors]") {
  // No obstacle: with occlusion every robot's ring hits the payload and its teammates; each
  // robot drops what lies within the footprint it assumes, so FIRAS pushes nothing.
  const Scenario s = paper({"avoidance={enabled: true, law: firas, firas: {gain: 1.0, influence: 1.0}}",
                            "sensing={rays: 72, range: 2, occlusion: true}", "simulation.duration=20"});
  Simulation sim(s), plain(paper({"simulation.duration=20"}));  // the same team without avoidance
  double worst = 0.0;
  for (int k = 0; k < 5000; ++k) {
    sim.step();
    plain.step();
    for (const auto& a : sim.agents()) worst = std::max(worst, a.repulsion().norm());
  }
  CHECK(worst == 0.0);
  CHECK(sim.state().com == plain.state().com);  // step for step the run without avoidance
}

TEST_CASE("sensors: each robot assumes its grasp with avoidance.grasp_error's relative spread", "[sensors][errors]") {
  std::vector<double> arm, side;
  for (int seed = 1; seed <= 60; ++seed) {
    const Scenario s = paper({"avoidance={enabled: true, law: gap, grasp_error: 0.05}", "sensing={range: 4}",
                              "simulation.seed=" + std::to_string(seed), "simulation.duration=1"});
    Simulation sim(s);
    const World& w = sim.world();
    for (int i = 0; i < w.robot_count(); ++i) {
      const auto& g = sim.agents()[i].grasp();
      const Eigen::Vector2d true_arm = w.robot_position(i) - w.payload_position();
      arm.push_back(g.offset.norm() / true_arm.norm() - 1.0);
      CHECK((g.offset.normalized() - true_arm.normalized()).norm() < 1e-9);  // the arm's length, not its direction
      side.push_back((g.half_extents.x() - s.robots.radius) / (0.5 * s.payload.size.x()) - 1.0);
    }
  }
  CHECK(spread(arm).second == Approx(0.05).epsilon(0.15));
  CHECK(spread(side).second == Approx(0.05).epsilon(0.15));
  std::set<double> distinct(arm.begin(), arm.end());
  CHECK(distinct.size() == arm.size());  // every robot its own draw
}

TEST_CASE("sensors: a law that reads the compass with the compass switched off is a located error",
          "[sensors][bad-input]") {
  try {
    carry::test::scenario_from(
        "avoidance: {enabled: true, law: gap, gap: {heading_hold: 0.5}}\n"
        "sensing: {range: 4, heading: {enabled: false}}\n");
    FAIL("accepted");
  } catch (const InputError& e) {
    const std::string what = e.what();
    INFO(what);
    CHECK(what.find("sensing") != std::string::npos);
    CHECK(what.find("compass") != std::string::npos);
    CHECK(what.find("heading_hold") != std::string::npos);
    CHECK(what.find(":2:") != std::string::npos);  // the line of sensing:
  }
  // The same law without the hold needs no compass.
  CHECK_NOTHROW(carry::test::scenario_from(
      "avoidance: {enabled: true, law: gap, gap: {heading_hold: 0}}\nsensing: {range: 4, heading: {enabled: false}}\n"));
}
