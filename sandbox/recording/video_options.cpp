#include "sandbox/recording/video_options.h"

#include <algorithm>
#include <cmath>

#include "sandbox/simulation/world.h"

namespace carry::sandbox {

int video_frame_count(double duration, double fps, double speed) {
  return static_cast<int>(std::ceil(duration * fps / speed - 1e-9));
}

RunExtent::RunExtent(const Scenario& sc)
    : lo_(sc.payload.position), hi_(sc.payload.position),
      reach_(0.5 * sc.payload.size.norm() + sc.robots.radius),
      every_(std::max(1LL, std::llround(sc.simulation.duration / sc.simulation.dt) / 400)) {
  if (sc.task.goal.enabled) {  // the goal region is in the picture, reached or not
    const Eigen::Vector2d g = sc.task.goal.position, r = Eigen::Vector2d::Constant(sc.task.goal.tolerance);
    lo_ = lo_.cwiseMin(g - r);
    hi_ = hi_.cwiseMax(g + r);
  }
}

void RunExtent::take(const Simulation& sim) {
  const Eigen::Vector2d c = sim.world().payload_position(), r = Eigen::Vector2d::Constant(reach_);
  lo_ = lo_.cwiseMin(c - r);
  hi_ = hi_.cwiseMax(c + r);
}

}  // namespace carry::sandbox
