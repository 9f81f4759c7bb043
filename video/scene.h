#pragma once
// A read-only view of the world at one instant: what the renderer draws. Plain
// data filled by sandbox/, so video/ needs neither Box2D nor the simulation.

#include <Eigen/Core>
#include <memory>
#include <string>
#include <vector>

namespace carry::video {

/// An obstacle as drawn: a closed outline (box, circle, polygon) or a line (walls).
struct ObstacleView {
  std::vector<Eigen::Vector2d> outline;  ///< world [m]
  bool closed = true;
};

/// A friction patch of the floor, drawn under everything else.
struct PatchView {
  std::vector<Eigen::Vector2d> outline;  ///< closed, world [m]
  double mu_f = 0.0, mu_v = 0.0;
};

/// One range ray that hit an obstacle.
struct RayHitView {
  Eigen::Vector2d to = Eigen::Vector2d::Zero();  ///< the sensed point, world [m]
};

/// One range ray of the ring: where it ends and whether an obstacle stopped it there.
struct RayEndView {
  Eigen::Vector2d to = Eigen::Vector2d::Zero();  ///< world [m]
  bool hit = false;
};

struct RobotView {
  Eigen::Vector2d position = Eigen::Vector2d::Zero();  ///< [m]
  Eigen::Vector2d force = Eigen::Vector2d::Zero();     ///< applied force u_i [N]
  Eigen::Vector2d repulsion = Eigen::Vector2d::Zero(); ///< the avoidance law's part of it [N]
  Eigen::Vector2d coulomb_error = Eigen::Vector2d::Zero();  ///< a_if^ - a_if, equal shares [N]
  std::vector<RayHitView> ray_hits;  ///< its rays that see an obstacle
  /// Each of its rays, hit or not: filled for the selected robot only.
  std::vector<RayEndView> rays;
  double sensor_range = 0.0;         ///< [m]; 0 without a sensor
  /// The avoidance law's mode ("free", "left", "blocked", ...); empty without avoidance.
  std::string avoidance_mode;
  Eigen::Vector2d tracked_velocity = Eigen::Vector2d::Zero();  ///< what its control law tracks [m/s]
  /// After a failure (robots.failures): "stopped", "constant" or "detached"; empty while working.
  std::string failure;
};

struct SceneView {
  double t = 0.0;  ///< [s]
  Eigen::Vector2d payload_center = Eigen::Vector2d::Zero();
  double payload_angle = 0.0;  ///< [rad]
  Eigen::Vector2d payload_size = Eigen::Vector2d::Ones();
  double robot_radius = 0.03;
  Eigen::Vector2d com = Eigen::Vector2d::Zero();           ///< system centre of mass [m]
  Eigen::Vector2d com_velocity = Eigen::Vector2d::Zero();  ///< [m/s]
  double omega = 0.0;                                      ///< [rad/s]
  std::vector<RobotView> robots;
  std::shared_ptr<const std::vector<ObstacleView>> obstacles;  ///< shared: static between frames
  std::shared_ptr<const std::vector<PatchView>> patches;       ///< friction patches; null or empty without
  std::vector<Eigen::Vector2d> route;  ///< planned goal lines as a polyline; empty without a plan
  int active_segment = -1;             ///< the goal line robot 1 follows now
  double route_deviation = 0.0;        ///< centre of mass from the planned polyline [m]
  bool draw_rays = true;
  /// The robot the window's user picked (its rays drawn in full, a ring round it); -1: none.
  int selected_robot = -1;

  // The goal region (task.goal) and when the centre of mass entered it.
  bool has_goal = false;
  Eigen::Vector2d goal = Eigen::Vector2d::Zero();  ///< [m]
  double goal_tolerance = 0.0;                     ///< [m]
  double goal_time = -1.0;                         ///< [s]; < 0 while not reached
  bool run_ended = false;                          ///< the run's last state: charts end at its time

  // The task: the desired line through line_origin along line_direction (unit).
  Eigen::Vector2d line_origin = Eigen::Vector2d::Zero();
  Eigen::Vector2d line_direction = Eigen::Vector2d::UnitX();
  double v_des = 0.1;      ///< v_des(t) now [m/s]
  double v_nominal = 0.1;  ///< the speed arrows are scaled by (constant while v_des(t) varies) [m/s]
  std::string controller;  ///< e.g. "composite"
  std::string avoidance;   ///< the avoidance law, e.g. "gap"; empty when off

  // Eq. (6) in the task frame (with a route: in the frame of the active goal line,
  // Simulation::path_tracking), and the rotation theta - theta(0).
  Eigen::Vector2d sigma = Eigen::Vector2d::Zero();  ///< [m]
  Eigen::Vector2d s = Eigen::Vector2d::Zero();      ///< [m/s]
  double rotation = 0.0;                            ///< [rad]
};

}  // namespace carry::video
