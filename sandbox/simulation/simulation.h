#pragma once
// One simulation's state and its step: the World, one TransportAgent per robot, and the
// tracking errors of eq. (6) in the task frame. Each robot's agent gets only its own
// Measurement; forces are held between control ticks (zero-order hold). The fixed-step
// loop that drives it, with its observers, is run/step_loop.h.

#include <Eigen/Core>
#include <cmath>
#include <memory>
#include <vector>

#include "agents/transport_agent.h"
#include "obstacles/range_scan.h"
#include "sandbox/model/scenario.h"
#include "sandbox/simulation/robot_io.h"

namespace carry::sandbox {

class World;   // world.h: the Box2D world, private to carry's libraries
class Sensor;  // sensor.h
}  // namespace carry::sandbox
namespace carry::agents {
class AgentBatch;  // agent_batch.h
}  // namespace carry::agents
namespace carry::sandbox {

/// Errors of the system's centre of mass in the task frame (x along the target
/// heading d, y to its left), eq. (6): s = [x_o'.d - v_des(t), x_o'.n], sigma = int s;
/// sigma_y is the drift from the desired line. x_o is World::com_position(), kept
/// in double.
struct TrackingErrors {
  Eigen::Vector2d sigma = Eigen::Vector2d::Zero();  ///< [m]
  Eigen::Vector2d s = Eigen::Vector2d::Zero();      ///< [m/s]
};

/// The state at one instant in plain numbers, as an embedding program (or the Python
/// module) reads it: the system's centre of mass and the payload, then each robot.
struct SimulationState {
  double time = 0.0;                                          ///< [s]
  Eigen::Vector2d com = Eigen::Vector2d::Zero();              ///< the system's centre of mass [m]
  Eigen::Vector2d com_velocity = Eigen::Vector2d::Zero();     ///< [m/s]
  Eigen::Vector2d payload_position = Eigen::Vector2d::Zero(); ///< the payload's own centre [m]
  double payload_angle = 0.0;                                 ///< [rad]
  double payload_angular_velocity = 0.0;                      ///< [rad/s]
  TrackingErrors tracking;                                    ///< eq. (6), path_tracking()
  long long contacts = 0;                                     ///< with obstacles, begun so far
  struct Robot {
    Eigen::Vector2d position = Eigen::Vector2d::Zero();  ///< [m]
    Eigen::Vector2d velocity = Eigen::Vector2d::Zero();  ///< [m/s]
    Eigen::Vector2d force = Eigen::Vector2d::Zero();     ///< applied (capped, held) [N]
    bool attached = true, failed = false;
  };
  std::vector<Robot> robots;
};

class Simulation {
 public:
  explicit Simulation(const Scenario& scenario);
  ~Simulation();
  Simulation(const Simulation&) = delete;
  Simulation& operator=(const Simulation&) = delete;

  /// One physics step, preceded by a control tick when one is due.
  void step();
  /// At the duration, at the goal when the scenario stops there, or still for
  /// simulation.stop_on_stall seconds when it asks for that.
  bool finished() const {
    return steps_ >= total_steps_ || (scenario().task.goal.stop && goal_time_ >= 0.0) || stopped_still_;
  }
  /// When the centre of mass first entered the goal region [s]; < 0 if not (yet).
  double goal_time() const { return goal_time_; }
  /// Robot i's latest range rays (empty without a range scan), for drawing.
  const std::vector<obstacles::RangeRay>& rays(int i) const;
  long long steps() const { return steps_; }
  /// Robots whose failure (robots.failures) has happened.
  int failed_robots() const;
  bool robot_failed(int i) const { return actuators_[i].failed(); }
  /// Robot-ticks at which a force was capped at robots.max_force, over all robots.
  long long saturated_ticks() const;
  /// Control ticks so far.
  long long control_ticks() const { return ticks_; }
  long long total_steps() const { return total_steps_; }
  /// Simulated time [s].
  double time() const;
  int robot_count() const { return static_cast<int>(agents_.size()); }
  /// The state now, copied out (the estimates are each agent's: agents()).
  SimulationState state() const;

  /// The Box2D world, for carry's own layers (world.h is not installed); an embedding
  /// program reads the state through time(), com_position(), ... below.
  const World& world() const { return world_; }
  /// Each robot's agent. Plain agents (agents/agent_batch.h) are stepped as one batch and
  /// written back here when this is called after a tick: not safe from two threads at once.
  const std::vector<agents::TransportAgent>& agents() const {
    if (agents_stale_) store_batch();
    return agents_;
  }
  /// Whether the agents are stepped as one batch (agents/agent_batch.h): every agent plain.
  bool batched() const { return batch_ != nullptr; }
  /// What robot i read at its last control tick: its own sensors' readings (the window shows
  /// them). A batch that reads the velocity sensors alone keeps them and writes them here on
  /// demand: not safe from two threads at once.
  const agents::Measurement& measurement(int i) const;
  const Scenario& scenario() const { return scenario_; }
  TrackingErrors tracking() const;
  /// With a planned route, eq. (6) per goal line, in the frame of the line robot 1
  /// follows now (d_k along it, n_k to its left; past the last line, the last line's):
  ///   sigma = [plan's arc length to corner_k + (x_o - corner_k).d_k - min(v_des t, L),
  ///            (x_o - corner_k).n_k],   s = [x_o'.d_k - v_des_k, x_o'.n_k],
  /// with L the plan's length, v_des_k = 0 past the last line, x_o com_position().
  /// Equals tracking() for a one-line route from the start along the heading, and is
  /// tracking() without a route.
  TrackingErrors path_tracking() const;
  const Eigen::Vector2d& heading() const { return heading_; }
  /// sigma_y of tracking(), alone: the centre of mass's distance left of the desired line
  /// (x_o - x_o(0)).n [m], for what needs it at every step (the summary).
  double lateral_drift() const;

  /// Interactive changes (the window): the controller, task speed, avoidance, sensing and
  /// floor coefficients of `edited` become the run's, so that what the HUD, sigma and a
  /// saved file read is what the agents run with. Each agent keeps its state and gets
  /// agent_config(edited, i) (a robot's own overrides stay); the sensors that the change
  /// concerns are made anew (the range scan when sensing is switched on or resized).
  void set_parameters(const Scenario& edited);
  World& world_mut() { return world_; }
  double initial_angle() const { return angle0_; }
  /// The system's centre of mass at t = 0: the desired line passes through it.
  const Eigen::Vector2d& initial_com() const { return com0_; }

 private:
  void control_tick();
  void batch_tick();    // control_tick() of a team of plain agents
  void make_batch();    // batch_, when every agent is plain
  void store_batch() const;  // the batch's state into agents_
  void fill_measurement(int i) const;  // measurements_[i] from the batch's readings
  void apply_failures();  // those due by now; sets next_failure_

  Scenario scenario_;  // the obstacles and floor of the window's edits live in world_'s definition
  std::unique_ptr<World> world_owner_;  // behind a pointer, so that Box2D stays out of this header
  World& world_;
  mutable std::vector<agents::TransportAgent> agents_;  // behind the batch while it runs
  std::unique_ptr<agents::AgentBatch> batch_;           // null: each agent steps itself
  bool lean_reads_ = false;   // the batch reads the velocity sensors alone
  std::vector<VelocitySensor*> velocity_hardware_;  // in sensors_, null for an ideal one (lean_reads_)
  double batch_tick_time_ = -1.0;  // the batch's last tick [s]; < 0: none since it was made
  mutable bool agents_stale_ = false;                   // the batch has ticked since store_batch()
  std::vector<std::vector<std::unique_ptr<Sensor>>> sensors_;  // each robot's (sensor.h)
  mutable std::vector<agents::Measurement> measurements_;  // reused each tick
  std::vector<Actuator> actuators_;                       // one per robot
  double next_failure_ = INFINITY;                        // [s]
  std::vector<Eigen::Vector2d> line_start_;  // each goal line's corner, in the world
  std::vector<double> line_arc_;             // the plan's arc length at each corner [m]
  double route_length_ = 0.0;                // [m]
  double goal_time_ = -1.0;
  double moving_at_ = 0.0;      // last time the team moved, with stop_on_stall [s]
  bool stopped_still_ = false;  // still for stop_on_stall
  Eigen::Vector2d heading_, normal_, com0_;
  double angle0_ = 0.0;
  long long steps_ = 0, total_steps_ = 0;
  int control_every_ = 1;
  int until_tick_ = 0;  // steps until the next control tick
  long long ticks_ = 0;
  double control_period_ = 0.0;  // [s]
};

}  // namespace carry::sandbox
