#include "sandbox/recording/scene_capture.h"

#include <algorithm>
#include <cmath>

#include "sandbox/model/polyline.h"
#include "sandbox/simulation/world.h"

namespace carry::sandbox {

namespace {

Eigen::Vector2d motion_direction(const Simulation& sim) {
  const Eigen::Vector2d& v = sim.world().com_velocity();
  return v.norm() > 1e-9 ? Eigen::Vector2d(v.normalized()) : sim.heading();
}

}  // namespace

std::vector<Eigen::Vector2d> coulomb_errors(const Simulation& sim) {
  const World& w = sim.world();
  const double share = w.coulomb_limit() / w.robot_count();  // mu_f m g, or the patches' limit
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
  auto patches = std::make_shared<std::vector<video::PatchView>>();
  for (const auto& p : scenario.floor.patches) patches->push_back({obstacles::outline(p.region), p.mu_f, p.mu_v});
  patches_ = patches;
}

video::SceneView SceneCapture::operator()(const Simulation& sim, int selected) const {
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
    v.robots[i].repulsion = sim.agents()[i].repulsion();
    v.robots[i].coulomb_error = errors[i];
    if (sc.sensing.enabled) v.robots[i].sensor_range = sc.sensing.sensor.range;
    for (const auto& r : sim.rays(i))
      if (r.hit) v.robots[i].ray_hits.push_back({v.robots[i].position + r.distance * r.direction});
    if (i == selected)
      for (const auto& r : sim.rays(i)) v.robots[i].rays.push_back({v.robots[i].position + r.distance * r.direction, r.hit});
    if (!w.attached(i)) {
      v.robots[i].failure = "detached";
    } else if (sim.robot_failed(i)) {
      const auto hw = robot_hardware(sc.team, sc.controller.gains, i);
      v.robots[i].failure = hw.failure && hw.failure->mode == FailureMode::Constant ? "constant" : "stopped";
    }
    if (sc.avoidance.enabled) {
      v.robots[i].avoidance_mode = sim.agents()[i].avoidance_mode_name();
      v.robots[i].tracked_velocity = sim.agents()[i].tracked_velocity();
    }
  }
  v.selected_robot = selected >= 0 && selected < w.robot_count() ? selected : -1;
  v.obstacles = obstacles_;
  v.patches = patches_;
  v.route = sc.task.route;
  if (!v.route.empty()) {
    v.active_segment = static_cast<int>(sim.agents().front().segment());
    v.route_deviation = distance_to_polyline(v.route, w.com_position());
  }
  if (sc.task.goal.enabled) {
    v.has_goal = true;
    v.goal = sc.task.goal.position;
    v.goal_tolerance = sc.task.goal.tolerance;
    v.goal_time = sim.goal_time();
    v.run_ended = sim.finished();
  }
  v.line_origin = sim.initial_com();
  v.line_direction = sim.heading();
  v.v_des = desired_speed(sc, w.time());
  v.v_nominal = nominal_speed(sc);
  v.controller = sc.controller.gains.law;
  if (sc.avoidance.enabled) v.avoidance = sc.avoidance.law;
  const TrackingErrors e = sim.path_tracking();  // eq. (6), per goal line with a plan
  v.sigma = e.sigma;
  v.s = e.s;
  v.rotation = w.payload_angle() - sim.initial_angle();
  return v;
}

double typical_robot_force(const Scenario& sc) {
  const double resistance = sc.floor.mu_f * system_mass(sc) * sc.floor.g + sc.floor.mu_v * nominal_speed(sc);
  return std::max(resistance / sc.robots.attach.size(), 1e-3);
}

}  // namespace carry::sandbox
