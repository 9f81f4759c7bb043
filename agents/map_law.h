#pragma once
// The map law (`avoidance.law: map`): the gap law (gap_law.h, every key of it) steered along
// a way planned through what the robot has seen so far, once the team stands. Each robot,
// from its own scan, velocity, compass and grasp alone:
//
//   remember  every hit of its ring, placed from its own odometry in its own grid
//             (local_map.h) in the payload's starting frame, and every half second the
//             cells its rays passed through (seen free); what the payload hides now, or what
//             the team has turned away from, stays known;
//   plan      once its own velocity has stayed under a tenth of v_des for `stand` seconds
//             (the team stands: a welded team's robots all read it), or, with `progress`,
//             once the payload's centre (from its own odometry) has gone less than a quarter
//             of v_des x `progress` along the line in the last `progress` seconds (the team
//             slides along a wall, away from an opening), every `replan` seconds
//             while the straight way home (the gap law's, back to the goal line) meets a
//             remembered obstacle within `horizon` metres: A* for the footprint's centre (the
//             payload's box grown by `margin`, at its starting angle, which the compass's hold
//             keeps) to `horizon` metres ahead along the goal line round everything
//             remembered, back out of a trap's mouth if it has to; until the way home is clear
//             and the payload is a metre past where it stood;
//   steer     its gap law then takes as the task's direction the way to the point `pursuit`
//             metres along that path, and avoids what it sees now as it always does (its
//             side rules, `slide`, `agree`); `defer` weighs how much of the path's first
//             3 m the robot has seen (now or before) instead of what the payload hides now.
//             Otherwise the gap law alone, as `avoidance.law: gap` with the same keys.
//
// Teammates agree without a message as far as they remember the same obstacles: each places
// its hits in the same frame (the payload centre's start, from its own odometry, compass and
// grasp), so robots that have seen the same walls plan the same way round them (the search,
// and a tie-break towards the right of the line, are the same code), and firmly so once the
// team has stood for `agree` seconds; a robot whose plan runs through what it has not seen
// follows the team's motion (defer), so the robots that have seen the way lead.

#include <deque>
#include <optional>
#include <vector>

#include "agents/avoidance_law.h"
#include "agents/gap_law.h"
#include "agents/local_map.h"

namespace carry::agents {

struct MapGains {
  double cell = 0.1;      ///< [m] the grid's cells, > 0
  double margin = 0.05;   ///< [m] round the payload's box in the plan, >= 0
  double horizon = 8.0;   ///< [m] the plan's goal ahead along the line, and the straight way checked, > 0
  double replan = 1.0;    ///< [s] between plans, > 0
  double pursuit = 1.5;   ///< [m] along the path to the point steered at, > 0
  double stand = 3.0;     ///< [s] the team stood this long: plan; 0: whenever the way home is blocked, >= 0
  double progress = 0.0;  ///< [s] the team gained under v_des x this / 4 along the line in this long: plan; 0: off, >= 0
};

class MapLaw : public AvoidanceLaw {
 public:
  enum Mode { Planned = 4 };  // 0-3: the gap law's; 4: free of what it sees, steered by the plan

  /// The gap law's keys and cell, margin, horizon, replan, pursuit, stand, progress.
  static const ParamTable& table();
  explicit MapLaw(const Params& params);
  std::unique_ptr<AvoidanceLaw> clone() const override { return std::make_unique<MapLaw>(*this); }
  AvoidanceCommand act(const AvoidanceInput& in) override;
  void set_params(const Params& params) override;
  const char* mode_name(int mode) const override;
  bool reads_scan(bool new_scan) const override { return new_scan || gap_.reads_scan(new_scan); }
  bool uses_compass() const override { return gap_.uses_compass(); }

  /// Steering by a plan at this tick.
  bool planned() const { return planned_; }
  /// The team has stood (or made too little progress) and the robot plans until it is past
  /// (MapGains::stand, MapGains::progress).
  bool escaping() const { return escaping_; }
  /// The unit direction to the pursuit point of the last plan.
  const Eigen::Vector2d& steer() const { return steer_; }
  /// What defer weighs while planned: the fraction of the path's first metres seen.
  double sight() const { return sight_; }
  /// The robot's grid (null before its first tick).
  const LocalMap* map() const { return map_ ? &*map_ : nullptr; }
  /// The payload centre's displacement from its start, as this robot's odometry, compass and grasp give it [m].
  const Eigen::Vector2d& centre() const { return centre_; }

 private:
  void remember(const AvoidanceInput& in, const Eigen::Vector2d& robot, double rotation);
  void plan(const AvoidanceInput& in, const Eigen::Vector2d& d, const Eigen::Vector2d& home);
  // The fraction of the planned path's first metres that the robot has seen (for defer).
  double path_sight(const AvoidanceInput& in, const std::vector<Eigen::Vector2d>& path) const;
  // MapGains::progress: the centre gained too little along d in the window (samples kept).
  bool slow(double t, const Eigen::Vector2d& d, double v);

  GapLaw gap_;
  MapGains gains_;
  double return_gain_ = 0.0, max_turn_ = 0.0, agree_ = 0.0;  // the gap law's
  std::optional<LocalMap> map_;  // made at the first tick, from the grasp
  Eigen::Vector2d odometry_ = Eigen::Vector2d::Zero();  // own, from own velocity [m]
  Eigen::Vector2d centre_ = Eigen::Vector2d::Zero();
  Eigen::Vector2d velocity_lp_ = Eigen::Vector2d::Zero();  // own velocity, low-passed [m/s]
  Eigen::Vector2d steer_ = Eigen::Vector2d::UnitX();   // the plan's direction (unit)
  Eigen::Vector2d given_ = Eigen::Vector2d::Zero();    // the direction last given to the gap law (unit)
  double still_for_ = 0.0;  // time the own velocity has stayed under a tenth of v_des [s]
  double sight_ = 1.0;
  double t_seen_ = -1e9;    // [s] the last scan whose rays marked what they passed
  double t_planned_ = -1e9; // [s]
  double stood_at_ = 0.0;   // along the line where the team stood [m]
  std::deque<Eigen::Vector2d> trail_;  // the centre every kTrailEvery s while not escaping (MapGains::progress)
  double t_trail_ = -1e9;   // [s] the last sample of trail_
  bool escaping_ = false;
  bool planned_ = false;
  double t_prev_ = 0.0;
  bool started_ = false;
};

}  // namespace carry::agents
