// The range scan: robot i's ring of rays against the obstacles (obstacles/range_sensor.h),
// with its noise from its own stream of the seed (substream 1000 + i).

#include "obstacles/random.h"
#include "sandbox/simulation/sensors/builtin_sensors.h"

namespace carry::sandbox {

namespace {

class RangeScan : public Sensor {
 public:
  RangeScan(bool enabled, const obstacles::RangeSensorDef& def, std::uint64_t seed)
      : enabled_(enabled), sensor_(def, seed) {}
  void read(const World& world, int robot, agents::Measurement& m) override {
    if (!enabled_) return m.ranges.clear();
    sensor_.sense(world.box2d(), world.robot_position(robot), rays_);
    m.ranges.resize(rays_.size());
    for (std::size_t j = 0; j < rays_.size(); ++j) m.ranges[j] = {rays_[j].direction, rays_[j].distance, rays_[j].hit};
  }
  const std::vector<obstacles::RangeRay>* rays() const override { return &rays_; }
  bool changes_with(const Scenario& current, const Scenario& edited) const override {
    const auto &a = current.sensing, &b = edited.sensing;
    return a.enabled != b.enabled || a.sensor.range != b.sensor.range || a.sensor.rays != b.sensor.rays ||
           a.sensor.noise != b.sensor.noise;
  }

 private:
  bool enabled_;
  obstacles::RangeSensor sensor_;
  std::vector<obstacles::RangeRay> rays_;
};

}  // namespace

std::unique_ptr<Sensor> make_range_scan(const Scenario& s, int robot) {
  return std::make_unique<RangeScan>(s.sensing.enabled, s.sensing.sensor,
                                     obstacles::substream(s.simulation.seed, 1000 + robot));
}

}  // namespace carry::sandbox
