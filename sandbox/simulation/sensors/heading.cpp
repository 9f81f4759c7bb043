// The heading sensor: robot i's compass, its own body's angle in the world frame (the
// payload's angle while it is welded; where it was when it let go). Ideal: no noise yet.

#include "sandbox/model/sensor_keys.h"
#include "sandbox/simulation/sensors/builtin_sensors.h"

namespace carry::sandbox {

namespace {

class Compass : public Sensor {
 public:
  explicit Compass(bool enabled) : enabled_(enabled) {}
  void read(const World& world, int robot, agents::Measurement& m) override {
    m.heading = enabled_ ? world.robot_heading(robot) : 0.0;
    m.has_heading = enabled_;
  }
  bool changes_with(const Scenario& current, const Scenario& edited) const override {
    return current.sensing.block("heading") != edited.sensing.block("heading");
  }

 private:
  bool enabled_;
};

}  // namespace

std::unique_ptr<Sensor> make_heading_sensor(const Scenario& s, int) {
  return std::make_unique<Compass>(s.sensing.block("heading").flag("enabled"));
}

}  // namespace carry::sandbox
