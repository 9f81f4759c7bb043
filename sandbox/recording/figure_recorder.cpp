#include "sandbox/recording/figure_recorder.h"

#include <algorithm>
#include <cmath>

#include "sandbox/recording/scene_capture.h"
#include "sandbox/simulation/world.h"

namespace carry::sandbox {

FigureRecorder::FigureRecorder(const Scenario& sc, int samples, int snapshots) {
  const long long total = std::llround(sc.simulation.duration / sc.simulation.dt);
  sample_every_ = std::max(1LL, total / std::max(1, samples));
  total_steps_ = std::max(1LL, total);
  snapshots_ = std::max(2, snapshots);
  data_.payload_size = sc.payload.size;
  data_.robot_radius = sc.robots.radius;
  data_.line_direction = Eigen::Vector2d(std::cos(sc.task.heading), std::sin(sc.task.heading));
  for (const auto& o : sc.course.obstacles) {
    data_.obstacles.push_back(obstacles::outline(o));
    data_.obstacle_closed.push_back(obstacles::is_closed(o.shape));
  }
  data_.route = sc.task.route;
  for (const auto& p : sc.floor.patches) data_.patches.push_back(obstacles::outline(p.region));
  data_.has_goal = sc.task.goal.enabled;
  data_.goal = sc.task.goal.position;
  data_.goal_tolerance = sc.task.goal.tolerance;
  data_.title = sc.name + " (" + sc.controller.gains.law +
                ", N = " + std::to_string(sc.robots.attach.size()) + ")";
}

void FigureRecorder::observe(const Simulation& sim) {
  const long long k = sim.steps();
  const World& w = sim.world();
  if (k == 0) data_.line_origin = sim.initial_com();
  data_.goal_time = sim.goal_time();
  if (k % sample_every_ == 0 || sim.finished()) {
    video::FigureSample s;
    s.t = w.time();
    const TrackingErrors e = sim.path_tracking();  // eq. (6), per goal line with a plan
    s.sigma = e.sigma;
    s.s = e.s;
    s.rotation = w.payload_angle() - sim.initial_angle();
    s.omega = w.payload_angular_velocity();
    s.coulomb_error = coulomb_errors(sim);
    for (const auto& x : s.coulomb_error) s.coulomb_total_error += x;
    for (const auto& a : sim.agents()) s.viscous_sum += a.estimates()(3);
    s.viscous_true = w.definition().floor.mu_v;
    data_.samples.push_back(std::move(s));
    data_.trail.push_back(w.com_position());
  }
  const long long due = std::llround(double(next_snapshot_) * total_steps_ / (snapshots_ - 1));
  if (next_snapshot_ < snapshots_ && (k >= due || sim.finished())) {
    ++next_snapshot_;
    video::FigureSnapshot snap;
    snap.t = w.time();
    snap.payload_center = w.payload_position();
    snap.payload_angle = w.payload_angle();
    for (int i = 0; i < w.robot_count(); ++i) snap.robots.push_back(w.robot_position(i));
    data_.snapshots.push_back(std::move(snap));
  }
}

}  // namespace carry::sandbox
