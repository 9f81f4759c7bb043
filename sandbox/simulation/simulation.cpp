#include "sandbox/simulation/simulation.h"

#include <algorithm>
#include <cmath>

#include "agents/agent_batch.h"
#include "obstacles/random.h"
#include "sandbox/simulation/sensor.h"
#include "sandbox/simulation/sensors/builtin_sensors.h"
#include "sandbox/simulation/world.h"

namespace carry::sandbox {

Simulation::Simulation(const Scenario& scenario)
    : scenario_(scenario), world_owner_(std::make_unique<World>(world_def(scenario))), world_(*world_owner_) {
  const agents::AgentConfig config = agent_config(scenario);
  agents_.reserve(world_.robot_count());
  for (int i = 0; i < world_.robot_count(); ++i) {
    agents::Grasp grasp;  // what robot i assumes of its hold, fixed now: no payload state
    grasp.known = true;
    grasp.offset = world_.robot_position(i) - world_.payload_position();
    Eigen::Vector2d sides = scenario.payload.size;
    if (const double e = scenario.avoidance.grasp_error; e > 0.0) {
      // Relative errors of its arm and of the payload's sides, its own stream (substream 5000 + i).
      obstacles::Rng rng(obstacles::substream(scenario.simulation.seed, 5000 + i));
      grasp.offset *= 1.0 + e * obstacles::normal(rng);
      const double ex = e * obstacles::normal(rng), ey = e * obstacles::normal(rng);
      sides = sides.cwiseProduct(Eigen::Vector2d(1.0 + ex, 1.0 + ey));
    }
    grasp.half_extents = 0.5 * sides + Eigen::Vector2d::Constant(scenario.robots.radius);
    grasp.angle = world_.payload_angle();
    agents_.emplace_back(agent_config(scenario, i), grasp);
    actuators_.emplace_back(robot_hardware(scenario.team, scenario.controller.gains, i).max_force);
    sensors_.push_back(make_sensors(scenario, i));
  }
  for (const auto& f : scenario.team.failures) next_failure_ = std::min(next_failure_, f.time);
  measurements_.resize(world_.robot_count());
  heading_ = config.task.heading;
  normal_ = Eigen::Vector2d(-heading_.y(), heading_.x());
  com0_ = world_.com_position();
  angle0_ = world_.payload_angle();
  total_steps_ = std::llround(scenario.simulation.duration / scenario.simulation.dt);
  if (scenario.controller.control_dt > 0.0)
    control_every_ = static_cast<int>(
        std::llround(scenario.controller.control_dt / scenario.simulation.dt));
  control_period_ = control_every_ * scenario.simulation.dt;
  // The goal lines' corners, along the lines agent_config() made (it skips degenerate segments).
  const auto& lines = config.task.route;
  if (!lines.empty()) {
    Eigen::Vector2d corner = scenario.task.route.front();
    for (const auto& line : lines) {
      line_start_.push_back(corner);
      line_arc_.push_back(route_length_);
      corner += line.length * line.heading;
      route_length_ += line.length;
    }
  }
  make_batch();
}

// A team of plain agents (a law of composite_law.h, no avoidance, no goal lines) is stepped
// as one batch: their law reads its own velocity and last force alone. With only the
// built-in sensors and no range ring, the velocity sensor is then all that is read (not the
// compass, nor the ring switched off); another sensor may write the velocity, so with one
// every sensor is read as at any tick.
void Simulation::make_batch() {
  batch_.reset();
  lean_reads_ = false;
  velocity_hardware_.clear();
  batch_tick_time_ = -1.0;
  if (!agents::AgentBatch::takes(agents_)) return;
  batch_ = std::make_unique<agents::AgentBatch>(agents_);
  if (scenario_.sensing.enabled || !only_builtin_sensors()) return;
  std::vector<VelocitySensor*> hardware;
  for (auto& s : sensors_) {
    VelocitySensor* v = velocity_hardware(*s.front());
    if (!v) return;
    hardware.push_back(v->ideal() ? nullptr : v);  // an ideal one passes the truth, keeping nothing
  }
  velocity_hardware_ = std::move(hardware);
  lean_reads_ = true;
  for (auto& m : measurements_) m.has_heading = false, m.heading = 0.0;  // what it does not read
}

const agents::Measurement& Simulation::measurement(int i) const {
  if (lean_reads_ && world_.attached(i)) fill_measurement(i);
  return measurements_[i];
}

void Simulation::fill_measurement(int i) const {
  if (batch_tick_time_ < 0.0) return;  // nothing read since the batch was made
  agents::Measurement& m = measurements_[i];
  m.velocity = batch_->velocity(i);
  m.last_force = batch_->last_force(i);
  m.t = batch_tick_time_;
  m.dt = control_period_;
}

void Simulation::store_batch() const {
  batch_->store(agents_);
  agents_stale_ = false;
}

void Simulation::apply_failures() {
  const double t = world_.time();
  next_failure_ = INFINITY;
  for (const auto& f : scenario_.team.failures) {
    if (f.time > t) {
      next_failure_ = std::min(next_failure_, f.time);
      continue;
    }
    for (int i : f.robots) {
      if (actuators_[i].failed() || !world_.attached(i)) continue;
      actuators_[i].fail(f.mode, f.force);
      if (lean_reads_) fill_measurement(i);  // what it read last, kept from now on
      if (f.mode == FailureMode::Detach) world_.detach_robot(i);
      else world_.set_robot_force(i, actuators_[i].apply(Eigen::Vector2d::Zero()));  // from this step on
    }
  }
}

int Simulation::failed_robots() const {
  int n = 0;
  for (const auto& a : actuators_) n += a.failed() ? 1 : 0;
  return n;
}

long long Simulation::saturated_ticks() const {
  long long n = 0;
  for (const auto& a : actuators_) n += a.saturated_ticks();
  return n;
}

const std::vector<obstacles::RangeRay>& Simulation::rays(int i) const {
  static const std::vector<obstacles::RangeRay> none;
  for (const auto& s : sensors_[i])
    if (const auto* r = s->rays()) return *r;
  return none;
}

void Simulation::set_parameters(const Scenario& edited) {
  if (agents_stale_) store_batch();
  if (lean_reads_)
    for (int i = 0; i < world_.robot_count(); ++i) measurement(i);
  batch_.reset();  // made again below for the edited agents, from their state
  const Scenario before = scenario_;
  scenario_.controller.gains = edited.controller.gains;
  scenario_.task.v_des = edited.task.v_des;
  scenario_.task.profile = edited.task.profile;
  scenario_.avoidance = edited.avoidance;
  scenario_.sensing = edited.sensing;
  scenario_.floor.mu_f = edited.floor.mu_f;
  scenario_.floor.mu_v = edited.floor.mu_v;
  world_.set_floor(edited.floor.mu_f, edited.floor.mu_v);
  if (scenario_.sensing.enabled) world_.add_team_fixtures();  // the team's shapes stop rays
  for (int i = 0; i < static_cast<int>(agents_.size()); ++i) agents_[i].set_config(agent_config(scenario_, i));
  // Sensors the change concerns start anew (a ring resized or switched on); the others keep
  // their state (a velocity sensor's delay line, its noise stream).
  for (int i = 0; i < world_.robot_count(); ++i) {
    auto fresh = make_sensors(scenario_, i);  // one per kind, in the same order
    for (std::size_t k = 0; k < fresh.size(); ++k)
      if (sensors_[i][k]->changes_with(before, scenario_)) sensors_[i][k] = std::move(fresh[k]);
  }
  make_batch();
}

void Simulation::control_tick() {
  if (batch_) return batch_tick();
  const double t = world_.time();
  for (int i = 0; i < world_.robot_count(); ++i) {
    if (!world_.attached(i)) continue;          // let go: no longer part of the team
    agents::Measurement& m = measurements_[i];  // robot i's own readings, nothing else
    for (const auto& s : sensors_[i]) s->read(world_, i, m);
    m.last_force = world_.robot_force(i);  // what its motors applied (capped, or failed)
    m.t = t;
    m.dt = control_period_;  // exact, so the agents' filters keep their coefficients
    world_.set_robot_force(i, actuators_[i].apply(agents_[i].act(m)));
  }
}

// control_tick() for a batch of plain agents. Reading the velocity sensors alone, it keeps
// the readings in the batch; measurement() writes them into a robot's Measurement.
void Simulation::batch_tick() {
  const double t = world_.time();
  for (int i = 0; i < world_.robot_count(); ++i) {
    if (!world_.attached(i)) continue;
    if (lean_reads_) {
      Eigen::Vector2d v = world_.robot_velocity(i);
      if (VelocitySensor* s = velocity_hardware_[i]) v = s->read(v);
      batch_->read(i, v, world_.robot_force(i));
      continue;
    }
    agents::Measurement& m = measurements_[i];
    for (const auto& s : sensors_[i]) s->read(world_, i, m);
    m.last_force = world_.robot_force(i);
    m.t = t;
    m.dt = control_period_;
    batch_->read(i, m.velocity, m.last_force);
  }
  batch_->tick(t, control_period_);
  batch_tick_time_ = t;
  for (int i = 0; i < world_.robot_count(); ++i)
    if (world_.attached(i)) world_.set_robot_force(i, actuators_[i].apply(batch_->force(i)));
  agents_stale_ = true;
}

void Simulation::step() {
  if (world_.time() >= next_failure_) apply_failures();
  if (until_tick_ == 0) {  // a countdown: a 64-bit modulo each step costs more than it seems
    control_tick();
    ++ticks_;
    until_tick_ = control_every_;
  }
  --until_tick_;
  world_.step();
  ++steps_;
  const GoalDef& goal = scenario().task.goal;
  if (goal.enabled && goal_time_ < 0.0 && (world_.com_position() - goal.position).norm() <= goal.tolerance)
    goal_time_ = world_.time();
  if (const double still = scenario().simulation.stop_on_stall; still > 0.0) {
    const double t = world_.time(), vd = desired_speed(scenario(), t);
    if (vd <= 0.0 || world_.com_velocity().norm() >= kStallSpeedFraction * vd) moving_at_ = t;
    stopped_still_ = t - moving_at_ >= still - 1e-9;
  }
}

double Simulation::lateral_drift() const { return (world_.com_position() - com0_).dot(normal_); }

TrackingErrors Simulation::tracking() const {
  const Eigen::Vector2d dx = world_.com_position() - com0_;
  const Eigen::Vector2d v = world_.com_velocity();
  const Scenario& sc = scenario();
  const double t = world_.time();
  TrackingErrors e;
  e.sigma = {dx.dot(heading_) - sc.task.profile.distance(sc.task.v_des, t), lateral_drift()};
  e.s = {v.dot(heading_) - desired_speed(sc, t), v.dot(normal_)};
  return e;
}

TrackingErrors Simulation::path_tracking() const {
  if (line_start_.empty()) return tracking();
  const auto& lines = agents_.front().config().task.route;
  const std::size_t seg = agents_.front().segment();
  const std::size_t k = std::min(seg, lines.size() - 1);
  const Eigen::Vector2d d = lines[k].heading, n(-d.y(), d.x());
  const Eigen::Vector2d dx = world_.com_position() - line_start_[k];
  const Eigen::Vector2d v = world_.com_velocity();
  const Scenario& sc = scenario();
  const double t = world_.time();
  const double vd = seg < lines.size() ? desired_speed(sc, t) : 0.0;
  TrackingErrors e;
  e.sigma = {line_arc_[k] + dx.dot(d) - std::min(sc.task.profile.distance(sc.task.v_des, t), route_length_), dx.dot(n)};
  e.s = {v.dot(d) - vd, v.dot(n)};
  return e;
}

Simulation::~Simulation() = default;

double Simulation::time() const { return world_.time(); }

SimulationState Simulation::state() const {
  SimulationState st;
  st.time = world_.time();
  st.com = world_.com_position();
  st.com_velocity = world_.com_velocity();
  st.payload_position = world_.payload_position();
  st.payload_angle = world_.payload_angle();
  st.payload_angular_velocity = world_.payload_angular_velocity();
  st.tracking = path_tracking();
  st.contacts = world_.contact_count();
  st.robots.resize(world_.robot_count());
  for (int i = 0; i < world_.robot_count(); ++i) {
    auto& r = st.robots[i];
    r.position = world_.robot_position(i);
    r.velocity = world_.robot_velocity(i);
    r.force = world_.robot_force(i);
    r.attached = world_.attached(i);
    r.failed = robot_failed(i);
  }
  return st;
}

}  // namespace carry::sandbox
