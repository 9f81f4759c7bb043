// The robots' sensors behind one interface (sandbox/simulation/sensor.h): each robot has one
// of every registered kind, the ideal ones read exactly the world's truth of its own body, a
// compass switched off is a law without a compass, and a sensor registered here, outside the
// built-ins, takes its own keys from its own block and changes what the robots read. The
// sensors' errors are test_sensor_errors.cpp.

#include <catch2/catch.hpp>
#include <cmath>

#include "obstacles/random.h"
#include "sandbox/model/scenario_loader.h"
#include "sandbox/model/scenario_writer.h"
#include "sandbox/simulation/sensor.h"
#include "sandbox/simulation/simulation.h"
#include "test_support.h"

using namespace carry::sandbox;
using carry::test::source_path;

namespace {

// A test sensor: the robot's velocity reading scaled by `scale` (a miscalibrated odometer).
// It comes after the velocity sensor, so it acts on that sensor's reading.
class ScaledVelocity : public Sensor {
 public:
  explicit ScaledVelocity(double scale) : scale_(scale) {}
  void read(const World&, int, carry::agents::Measurement& m) override { m.velocity *= scale_; }
  bool changes_with(const Scenario& a, const Scenario& b) const override {
    return a.sensing.block("test_scale") != b.sensing.block("test_scale");
  }

 private:
  double scale_;
};

const SensorRegistrar test_scale("test_scale",
                                 {{"scale", "", carry::agents::ParamRange::positive(), {1.0}, "velocity reading factor"}},
                                 [](const Scenario& s, int) -> std::unique_ptr<Sensor> {
                                   return std::make_unique<ScaledVelocity>(s.sensing.block("test_scale").number("scale"));
                                 });

Scenario course(const std::string& name, const std::vector<std::string>& overrides = {}) {
  return load_scenario(source_path("assets/courses/" + name + ".yaml"), overrides);
}

}  // namespace

TEST_CASE("sandbox: every robot has one sensor of each kind, the ideal ones read its own truth", "[sandbox][sensors]") {
  // The ideal sensors: exact, the ring through the team at every tick.
  const Scenario s = course("clutter", {"simulation.duration=20",
                                        "sensing={rays: 24, range: 2.0, noise: 0.0, rate: 0, occlusion: false}",
                                        "avoidance.grasp_error=0"});
  const auto names = sensor_names();
  REQUIRE(names.size() >= 3);
  CHECK(names[0] == "velocity");
  CHECK(names[1] == "heading");
  CHECK(names[2] == "range_scan");
  Simulation sim(s);
  for (int k = 0; k < 2000; ++k) sim.step();  // 4 s: moving, turned a little
  const World& w = sim.world();
  for (int i = 0; i < w.robot_count(); ++i) {
    const auto sensors = make_sensors(s, i);
    CHECK(sensors.size() == names.size());
    carry::agents::Measurement m;
    for (const auto& sensor : sensors) sensor->read(w, i, m);
    CHECK(m.velocity == w.robot_velocity(i));  // ideal: the truth, no noise
    CHECK(m.has_heading);
    CHECK(m.heading == w.robot_heading(i));
    // The ring as the obstacles' range sensor casts it, from the robot's own position.
    carry::obstacles::RangeSensor ring(s.sensing.sensor, carry::obstacles::substream(s.simulation.seed, 1000 + i));
    std::vector<carry::obstacles::RangeRay> rays;
    ring.sense(w.box2d(), w.robot_position(i), rays);
    REQUIRE(m.ranges.size() == rays.size());
    for (std::size_t j = 0; j < rays.size(); ++j) {
      CHECK(m.ranges[j].distance == rays[j].distance);
      CHECK(m.ranges[j].hit == rays[j].hit);
    }
  }
}

TEST_CASE("sandbox: a law that does not read the compass runs the same without it, and the compass matters to one that does",
          "[sandbox][sensors]") {
  // heading_hold 0: the gap law reads no compass, so switching the compass off changes
  // nothing, step for step; heading_hold > 0 with the compass off is refused (test_sensor_errors).
  const std::vector<std::string> common = {"simulation.duration=120"};
  auto off = common, fixed = common;
  off.push_back("sensing.heading.enabled=false");
  off.push_back("avoidance.gap.heading_hold=0");
  fixed.push_back("avoidance.gap.heading_hold=0");
  Simulation a(course("gap_compass", off)), b(course("gap_compass", fixed)), c(course("gap_compass", common));
  bool differs_from_compass = false;
  while (!a.finished()) {
    a.step(), b.step(), c.step();
    REQUIRE(a.world().payload_position() == b.world().payload_position());
    differs_from_compass = differs_from_compass || a.world().payload_angle() != c.world().payload_angle();
  }
  CHECK(differs_from_compass);  // the compass mattered to the law that holds the heading
}

TEST_CASE("sandbox: a sensor registered outside the built-ins reads its own block and acts", "[sandbox][sensors]") {
  // An odometer that reads half the speed: each robot's law pushes until it reads v_des,
  // so the team runs at about twice it. Scale 1 is the paper's run exactly.
  const Scenario paper = load_scenario(source_path("assets/scenarios/paper_n6.yaml"), {"simulation.duration=200"});
  const Scenario half = load_scenario(source_path("assets/scenarios/paper_n6.yaml"),
                                      {"simulation.duration=200", "sensing.test_scale.scale=0.5"});
  REQUIRE(half.sensing.block("test_scale").number("scale") == 0.5);
  CHECK_FALSE(half.sensing.enabled);  // another sensor's block alone leaves the range scan off
  Simulation a(paper), b(half);
  while (!a.finished()) a.step(), b.step();
  const double v = paper.task.v_des;
  CHECK(std::abs(a.world().com_velocity().norm() - v) < 0.01 * v);
  CHECK(std::abs(b.world().com_velocity().norm() - 2.0 * v) < 0.05 * v);
  // Its block round-trips through a saved file.
  const std::string path = carry::test::temp_dir("sensor_block") + "/saved.yaml";
  save_scenario(half, path);
  CHECK(load_scenario(path).sensing.block("test_scale").number("scale") == 0.5);
  CHECK_THROWS_WITH(load_scenario(source_path("assets/scenarios/paper_n6.yaml"), {"sensing.test_scale.gain=2"}),
                    Catch::Matchers::Contains("the sensor 'test_scale' takes scale"));
  // Unregistered, a robot has no such sensor; registered again, it has.
  const std::size_t kinds = sensor_names().size();
  SensorFactory f = unregister_sensor("test_scale");
  CHECK(sensor_names().size() == kinds - 1);
  CHECK(make_sensors(half, 0).size() == kinds - 1);
  register_sensor("test_scale", f);
  CHECK(sensor_names().back() == "test_scale");
  CHECK_THROWS_WITH(unregister_sensor("velocity"), Catch::Matchers::Contains("the built-ins cannot"));
  CHECK_THROWS_AS(unregister_sensor("no_such_sensor"), std::invalid_argument);
}
