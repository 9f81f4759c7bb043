// The velocity sensor: robot i's own velocity with its hardware's errors (robot_io.h),
// from its own stream of the seed (substream 2000 + i).

#include "obstacles/random.h"
#include "sandbox/simulation/robot_io.h"
#include "sandbox/simulation/sensors/builtin_sensors.h"

namespace carry::sandbox {

namespace {

class VelocityReading : public Sensor {
 public:
  VelocityReading(const VelocitySensorDef& def, std::uint64_t seed) : sensor_(def, seed) {}
  void read(const World& world, int robot, agents::Measurement& m) override {
    m.velocity = sensor_.read(world.robot_velocity(robot));
  }
  bool changes_with(const Scenario&, const Scenario&) const override { return false; }  // hardware: fixed
  VelocitySensor& hardware() { return sensor_; }

 private:
  VelocitySensor sensor_;
};

}  // namespace

std::unique_ptr<Sensor> make_velocity_sensor(const Scenario& s, int robot) {
  const RobotHardwareDef hw = robot_hardware(s.team, s.controller.gains, robot);
  return std::make_unique<VelocityReading>(hw.velocity_sensor, obstacles::substream(s.simulation.seed, 2000 + robot));
}

VelocitySensor* velocity_hardware(Sensor& s) {
  auto* v = dynamic_cast<VelocityReading*>(&s);
  return v ? &v->hardware() : nullptr;
}

}  // namespace carry::sandbox
