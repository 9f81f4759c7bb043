// The range scan: robot i's ring of rays against the obstacles (obstacles/range_sensor.h),
// with its noise from its own stream of the seed (substream 1000 + i). A scanner's rate
// (sensing.rate): the latest scan is held between scans, with its age, and copied into the
// robot's Measurement once, not at every tick. The directions the
// robot is given are the rays' turned by its compass's error (the ring is expressed in the
// world frame through the compass, heading.cpp). The ring turns with the robot: its ray j
// meets the same point of a rigid team all run long (agents/team_silhouette.h). A narrow ring (sensing.fov_deg) looks
// outward from the payload's centre through the robot; with occlusion the payload and the
// teammates stop rays, and the ring is mounted 1 cm outward of the robot's centre.

#include <atomic>
#include <cmath>

#include "obstacles/random.h"
#include "sandbox/simulation/sensors/builtin_sensors.h"

namespace carry::sandbox {

namespace {

constexpr double kMount = 0.01;  // [m]
std::atomic<unsigned long long> last_scan_id{0};  // every scan of the process its own number

class RangeScan : public Sensor {
 public:
  RangeScan(bool enabled, const obstacles::RangeSensorDef& def, std::uint64_t seed)
      : enabled_(enabled), def_(def), sensor_(def, seed) {}
  void read(const World& world, int robot, agents::Measurement& m) override {
    if (!enabled_) {
      m.ranges.clear();
      m.range_scan = 0;
      return;
    }
    const double t = world.time();
    if (scan_id_ == 0 || def_.rate <= 0.0 || t >= next_scan_ - 1e-9) {  // 0: not scanned yet
      scan(world, robot, m);
      scan_id_ = ++last_scan_id;
      scan_time_ = t;
      if (def_.rate > 0.0)
        while (next_scan_ <= t + 1e-9) next_scan_ += 1.0 / def_.rate;
    }
    // Scanned at every read (no rate), the scan is never read again: handed over, not copied.
    if (m.range_scan != scan_id_) {
      if (def_.rate <= 0.0) m.ranges.swap(held_);
      else m.ranges = held_;
      m.range_scan = scan_id_;
    }
    m.range_age = t - scan_time_;
  }
  const std::vector<obstacles::RangeRay>* rays() const override { return &rays_; }
  bool changes_with(const Scenario& current, const Scenario& edited) const override {
    const auto &a = current.sensing, &b = edited.sensing;
    return a.enabled != b.enabled || a.sensor.range != b.sensor.range || a.sensor.rays != b.sensor.rays ||
           a.sensor.noise != b.sensor.noise || a.sensor.rate != b.sensor.rate ||
           a.sensor.occlusion != b.sensor.occlusion || a.sensor.fov_deg != b.sensor.fov_deg;
  }

 private:
  void scan(const World& world, int robot, const agents::Measurement& m) {
    Eigen::Vector2d at = world.robot_position(robot);
    const Eigen::Vector2d out = at - world.payload_position();
    // The ring is mounted on the robot and turns with it (with the payload, for a welded robot).
    double turn = world.robot_heading(robot);
    if (def_.fov_deg < 360.0 && out.norm() > 1e-9) turn = std::atan2(out.y(), out.x());
    // Seeing its team, the ring sits kMount off the payload, outward: a ray cast from inside a
    // shape (the robot's centre is on the payload's edge) would not be stopped by it.
    if (def_.occlusion && out.norm() > 1e-9) at += kMount * out.normalized();
    sensor_.sense(world.box2d(), at, rays_, turn, world.robot_fixture(robot));
    // The compass's error turns every direction the robot believes (the heading sensor reads first).
    const double err = m.has_heading ? m.heading - world.robot_heading(robot) : 0.0;
    const double c = std::cos(err), s = std::sin(err);
    held_.resize(rays_.size());
    for (std::size_t j = 0; j < rays_.size(); ++j) {
      const Eigen::Vector2d& u = rays_[j].direction;
      held_[j] = {err == 0.0 ? u : Eigen::Vector2d(c * u.x() - s * u.y(), s * u.x() + c * u.y()), rays_[j].distance,
                  rays_[j].hit};
    }
  }

  bool enabled_;
  obstacles::RangeSensorDef def_;
  obstacles::RangeSensor sensor_;
  std::vector<obstacles::RangeRay> rays_;       // as cast, for drawing
  std::vector<agents::RangeReading> held_;      // as the robot reads them
  unsigned long long scan_id_ = 0;              // the latest scan's number; 0: none yet
  double scan_time_ = 0.0, next_scan_ = 0.0;    // [s]
};

}  // namespace

std::unique_ptr<Sensor> make_range_scan(const Scenario& s, int robot) {
  return std::make_unique<RangeScan>(s.sensing.enabled, s.sensing.sensor,
                                     obstacles::substream(s.simulation.seed, 1000 + robot));
}

}  // namespace carry::sandbox
