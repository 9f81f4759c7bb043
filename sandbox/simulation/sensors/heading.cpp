// The heading sensor: robot i's compass, its own body's angle in the world frame (the
// payload's angle while it is welded, the payload body's in rigid mode; where it was when
// it let go), with a compass's errors from its own stream of the seed (substream 4000 + i):
//   reading = truth + b + w(t) + n,  b ~ N(0, bias_deg^2) once per robot,
//   w a random walk, w(t + h) = w(t) + N(0, drift_deg^2 h),  n ~ N(0, noise_deg^2) per reading.
// The range ring is expressed in the world frame through this reading (range_scan.cpp).

#include <cmath>

#include "obstacles/random.h"
#include "sandbox/model/sensor_keys.h"
#include "sandbox/simulation/sensors/builtin_sensors.h"

namespace carry::sandbox {

namespace {

constexpr double kDeg = M_PI / 180.0;

class Compass : public Sensor {
 public:
  Compass(const agents::Params& p, std::uint64_t seed)
      : enabled_(p.flag("enabled")),
        noise_(p.number("noise_deg") * kDeg),
        drift_(p.number("drift_deg") * kDeg),
        rng_(seed) {
    bias_ = p.number("bias_deg") * kDeg * obstacles::normal(rng_);
  }
  void read(const World& world, int robot, agents::Measurement& m) override {
    m.has_heading = enabled_;
    if (!enabled_) {
      m.heading = 0.0;
      return;
    }
    const double t = world.time();
    if (drift_ > 0.0 && t > t_last_) walk_ += drift_ * std::sqrt(t - t_last_) * obstacles::normal(rng_);
    t_last_ = t;
    m.heading = world.robot_heading(robot) + bias_ + walk_ + (noise_ > 0.0 ? noise_ * obstacles::normal(rng_) : 0.0);
  }
  bool changes_with(const Scenario& current, const Scenario& edited) const override {
    return current.sensing.block("heading") != edited.sensing.block("heading");
  }

 private:
  bool enabled_;
  double noise_, drift_;  // [rad], [rad/sqrt(s)]
  obstacles::Rng rng_;
  double bias_ = 0.0, walk_ = 0.0, t_last_ = 0.0;  // [rad], [rad], [s]
};

}  // namespace

std::unique_ptr<Sensor> make_heading_sensor(const Scenario& s, int robot) {
  return std::make_unique<Compass>(s.sensing.block("heading"), obstacles::substream(s.simulation.seed, 4000 + robot));
}

}  // namespace carry::sandbox
