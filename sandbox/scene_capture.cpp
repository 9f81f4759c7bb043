#include "sandbox/scene_capture.h"

#include <algorithm>
#include <cmath>

#include "sandbox/route.h"

namespace carry::sandbox {

namespace {

Eigen::Vector2d motion_direction(const Simulation& sim) {
  const Eigen::Vector2d& v = sim.world().com_velocity();
  return v.norm() > 1e-9 ? Eigen::Vector2d(v.normalized()) : sim.heading();
}

}  // namespace

std::vector<Eigen::Vector2d> coulomb_errors(const Simulation& sim) {
  const auto& sc = sim.scenario();
  const World& w = sim.world();
  const double share = sc.floor.mu_f * w.total_mass() * sc.floor.g / w.robot_count();
  const Eigen::Vector2d truth = share * motion_direction(sim);
  std::vector<Eigen::Vector2d> e;
  e.reserve(w.robot_count());
  for (const auto& a : sim.agents()) e.push_back(a.estimates().segment<2>(1) - truth);
  return e;
}

SceneCapture::SceneCapture(const Scenario& scenario) {
  auto views = std::make_shared<std::vector<video::ObstacleView>>();
  for (const auto& o : scenario.course.obstacles)
    views->push_back({obstacles::outline(o), obstacles::is_closed(o.shape)});
  obstacles_ = views;
}

video::SceneView SceneCapture::operator()(const Simulation& sim) const {
  const auto& sc = sim.scenario();
  const World& w = sim.world();
  video::SceneView v;
  v.t = w.time();
  v.payload_center = w.payload_position();
  v.payload_angle = w.payload_angle();
  v.payload_size = sc.payload.size;
  v.robot_radius = sc.robots.radius;
  v.com = w.com_position();
  v.com_velocity = w.com_velocity();
  v.omega = w.payload_angular_velocity();
  const auto errors = coulomb_errors(sim);
  v.robots.resize(w.robot_count());
  for (int i = 0; i < w.robot_count(); ++i) {
    v.robots[i].position = w.robot_position(i);
    v.robots[i].force = w.robot_force(i);
    v.robots[i].coulomb_error = errors[i];
    if (sc.sensing.enabled) v.robots[i].sensor_range = sc.sensing.sensor.range;
    for (const auto& r : sim.rays(i))
      if (r.hit) v.robots[i].ray_hits.push_back({v.robots[i].position + r.distance * r.direction});
  }
  v.obstacles = obstacles_;
  v.route = sc.task.route;
  if (!v.route.empty()) {
    v.active_segment = static_cast<int>(sim.agents().front().segment());
    v.route_deviation = distance_to_polyline(v.route, w.com_position());
  }
  v.line_origin = sim.initial_com();
  v.line_direction = sim.heading();
  v.v_des = sc.task.v_des;
  v.controller = agents::adaptation_name(sc.controller.gains.adaptation);
  const TrackingErrors e = sim.path_tracking();  // eq. (6), per goal line with a plan
  v.sigma = e.sigma;
  v.s = e.s;
  v.rotation = w.payload_angle() - sim.initial_angle();
  return v;
}

double typical_robot_force(const Scenario& sc) {
  const double resistance = sc.floor.mu_f * system_mass(sc) * sc.floor.g + sc.floor.mu_v * sc.task.v_des;
  return std::max(resistance / sc.robots.attach.size(), 1e-3);
}

double run_bounds(const Scenario& scenario, Eigen::Vector2d& lo, Eigen::Vector2d& hi) {
  Simulation sim(scenario);
  const double half_diag = 0.5 * scenario.payload.size.norm() + scenario.robots.radius;
  lo = hi = sim.world().payload_position();
  // Sampling 400 times over the run is plenty: the payload moves slowly.
  const long long every = std::max(1LL, sim.total_steps() / 400);
  auto take = [&] {
    const Eigen::Vector2d c = sim.world().payload_position();
    lo = lo.cwiseMin(c - Eigen::Vector2d::Constant(half_diag));
    hi = hi.cwiseMax(c + Eigen::Vector2d::Constant(half_diag));
  };
  take();
  while (!sim.finished()) {
    sim.step();
    if (sim.steps() % every == 0 || sim.finished()) take();
    if (!sim.world().com_velocity().allFinite()) break;
  }
  return sim.world().time();
}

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
  data_.title = sc.name + " (" + agents::adaptation_name(sc.controller.gains.adaptation) +
                ", N = " + std::to_string(sc.robots.attach.size()) + ")";
}

void FigureRecorder::observe(const Simulation& sim) {
  const long long k = sim.steps();
  const World& w = sim.world();
  if (k == 0) data_.line_origin = sim.initial_com();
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
