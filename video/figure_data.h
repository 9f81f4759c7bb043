#pragma once
// What the paper's figures and a plan's map are drawn from, in plain numbers: the
// samples and snapshots a run records (recording/figure_recorder.h) and a plan's
// obstacles, path and footprints. Drawn by figures.h; carry's core fills them without
// OpenCV or cairo.

#include <Eigen/Core>
#include <string>
#include <vector>

namespace carry::video {

struct FigureSample {
  double t = 0.0;
  /// Eq. (6); with a planned route, in the frame of the active goal line.
  Eigen::Vector2d sigma = Eigen::Vector2d::Zero(), s = Eigen::Vector2d::Zero();
  double rotation = 0.0, omega = 0.0;
  /// Per robot a_if^ - a_if [N], with a_if = mu_f m g e_v / N (equal shares, world frame).
  std::vector<Eigen::Vector2d> coulomb_error;
  /// sum_i a_if^ - mu_f m g e_v [N]: needs no assumption on the shares.
  Eigen::Vector2d coulomb_total_error = Eigen::Vector2d::Zero();
  /// sum_i a_iv^ and the floor's mu_v [N s/m]: the viscous estimate against its truth.
  double viscous_sum = 0.0, viscous_true = 0.0;
};

struct FigureSnapshot {
  double t = 0.0;
  Eigen::Vector2d payload_center = Eigen::Vector2d::Zero();
  double payload_angle = 0.0;
  std::vector<Eigen::Vector2d> robots;
};

struct FigureData {
  std::string title;  ///< e.g. "paper_n6: composite adaptive, N = 6"
  Eigen::Vector2d payload_size = Eigen::Vector2d::Ones();
  double robot_radius = 0.03;
  Eigen::Vector2d line_origin = Eigen::Vector2d::Zero(), line_direction = Eigen::Vector2d::UnitX();
  std::vector<FigureSample> samples;
  std::vector<FigureSnapshot> snapshots;
  std::vector<Eigen::Vector2d> trail;  ///< centre of mass over the run
  std::vector<std::vector<Eigen::Vector2d>> obstacles;  ///< outlines, world [m]
  std::vector<bool> obstacle_closed;                    ///< per obstacle: polygon or line
  std::vector<Eigen::Vector2d> route;                   ///< planned goal lines, if any
  std::vector<std::vector<Eigen::Vector2d>> patches;    ///< friction patches' outlines, world [m]
  bool has_goal = false;                                ///< task.goal: drawn as a ring, filled once reached
  Eigen::Vector2d goal = Eigen::Vector2d::Zero();
  double goal_tolerance = 0.0, goal_time = -1.0;        ///< [m]; [s], < 0 if never reached
};

/// A map with a planned path, for plan.png.
struct PlanFigureData {
  std::string title;
  std::vector<std::vector<Eigen::Vector2d>> obstacles;  ///< outlines, world [m]
  std::vector<bool> closed;                             ///< per obstacle: polygon or line
  std::vector<Eigen::Vector2d> polyline;                ///< the plan, centre of mass [m]
  /// The footprint (payload box corners, then robot centres) at the start and at each vertex.
  std::vector<std::vector<Eigen::Vector2d>> footprints;
  double robot_radius = 0.03, clearance = 0.0;
  Eigen::Vector2d bounds_min{0, 0}, bounds_max{1, 1};
  Eigen::Vector2d goal{0, 0};
  double goal_tolerance = 0.5;
};

}  // namespace carry::video
