#pragma once
// The avoidance law "gap": a robot steers the velocity its control law tracks, not
// its force. Among candidate headings within max_turn of the task's direction d it
// picks the one nearest its way home (back to the goal line, from its own odometry)
// along which the team's footprint, grown by `clearance`, can move `lookahead` metres
// without meeting a point the robot senses; when none can, the freest one at a speed
// that falls to zero at the obstacle. The footprint is placed from the robot's grasp
// (where it holds the payload and the payload's size, known at the start; Grasp), so
// it assumes the payload keeps its starting angle, unless heading_hold > 0: then the robot
// reads its own compass, turns the footprint by the angle it shows and steers the team back
// to its starting angle (the payload's position and velocity are never sensed).
// The agent turns the control law's Coulomb estimate and integral with the heading
// (transport_agent.h), as at a goal line's corner with corner: rotate.
//
// Why the team agrees without communication: every robot places the sensed points in
// the same frame (the footprint's), so robots that see the same points rank headings
// alike; the way home is the same for all (equal odometry under translation); turns
// within 30 degrees of each other go to the goal line's side (to the right on it); a side
// once chosen is kept until the way home has been free for 2 s; and a robot whose own
// velocity shows the team going the other way follows it if it sees that way open.
// Robots that see nothing that matters track the way home, or, with `follow`, the way home
// bent towards the team's heading from their own velocity: with occlusion the payload hides
// an obstacle from the robots behind it, and those that see it must not be outvoted. With
// `defer` a robot that its grasp says is blind to the corridor ahead (the payload's box
// between it and most of the corridor, for a ring that sees its team: AvoidanceInput::
// team_in_view) tracks the payload's translation instead, from its own
// velocity less its point's share of the team's turn (its compass's rate): the team goes,
// and stops, where the robots that see the way ahead steer it.
//
// The choice is made at each new scan (a robot's planner runs at its scanner's rate,
// sensing.rate; every tick when 0) and stands until the next; the turn towards it, the way
// home and the compass's hold are followed at every control tick.

#include "agents/avoidance_law.h"

namespace carry::agents {

/// The gap law's parameters (its table's keys).
struct GapGains {
  double clearance = 0.15;     ///< margin kept around the team's footprint [m], > 0
  double lookahead = 3.0;      ///< free length a heading needs ahead [m], > 0
  double max_turn_deg = 80.0;  ///< the farthest heading from the task's [deg], in (0, 90)
  double return_gain = 0.05;   ///< back to the goal line when clear [1/s], >= 0
  /// From each robot's own compass, turn the team back to its starting angle at this rate
  /// [1/s], place the footprint at the angle it has, and take the goal-line offset of the
  /// payload's centre rather than of the robot; >= 0, 0: off (the fixed-angle law).
  double heading_hold = 0.0;
  /// A robot whose way home is clear bends it towards the team's heading, as its own velocity
  /// shows it, by this fraction, in [0, 1); 0: off. Robots that see an obstacle lead, and those
  /// that the payload hides it from follow them (a fixed point: with no leader, the way home).
  double follow = 0.0;
  /// A robot that turns the team round an obstacle adds to its turn the integral, at this rate
  /// [1/s], of how far the team's heading (its own velocity's) falls short of the one it chose,
  /// so that the team takes that heading however few robots see the obstacle; >= 0, 0: off.
  double lead = 0.0;
  /// A robot that sees less than this fraction of the corridor its team sweeps ahead (the
  /// rest hidden by the payload, from its grasp) defers: it tracks the team's motion as its
  /// own velocity shows it rather than its own choice, by as much as it is blind; in [0, 1),
  /// 0: off. The team then goes where the robots that see the way ahead steer it.
  double defer = 0.0;
  /// A robot blocked on its side (no heading within max_turn free for `lookahead`, slowing under
  /// half of v_des) slides instead, at half of v_des, along the freest heading on that side from
  /// square to the task's round to 135 degrees, if that heading is free for this many metres:
  /// once inside its clearance every heading that advances meets the obstacle [m], >= 0; 0: off.
  double slide = 0.0;
  /// A robot going round or blocked while its own velocity, low-passed, stays under a tenth
  /// of v_des for this long [s] takes the side of the fixed rule (towards the goal line, or
  /// to the right on it) and keeps it while the team stands: the same side for every robot,
  /// from the goal-line offset all of them compute alike; >= 0, 0: off. Two front robots
  /// that each chose a side round what *it* saw otherwise push the team both ways at once.
  double agree = 0.0;
  /// A deferring robot whose team has stood this long [s] (the translation it follows under a
  /// tenth of v_des) stops following it, as before the team first moved: its own choice at full
  /// weight, its integrators and estimates learning, until the team's translation reaches half
  /// of v_des again; >= 0, 0: off. A team whose robots all defer to a motion that has stopped
  /// otherwise stands for good.
  double restart = 0.0;
};

class GapLaw : public AvoidanceLaw {
 public:
  enum Mode { Free = 0, Left = 1, Right = 2, Blocked = 3 };

  static const ParamTable& table();
  /// `params` holds every key of table(), checked (the registry's).
  explicit GapLaw(const Params& params) { set_params(params); }
  std::unique_ptr<AvoidanceLaw> clone() const override { return std::make_unique<GapLaw>(*this); }
  AvoidanceCommand act(const AvoidanceInput& in) override;
  void set_params(const Params& params) override;
  const char* mode_name(int mode) const override;
  bool reads_scan(bool new_scan) const override { return new_scan || !decided_; }
  bool uses_compass() const override { return gains_.heading_hold > 0.0; }
  /// The direction the law is given (AvoidanceInput::target_velocity) turns by `angle` [rad]
  /// from the next tick on: the heading tracked, and the one decided, kept where they point
  /// (the map law turns its gap law's task along its plan).
  void rebase(double angle) {
    chosen_ -= angle;
    want_ -= angle;
  }
  /// What `defer` weighs instead of the corridor's visibility past the payload, in [0, 1]; < 0:
  /// that visibility again (the map law's robot, steering by its plan, says how much of the
  /// way ahead it has seen, now or before).
  void set_sight(double seen) { sight_ = seen; }

  /// How far the footprint (the payload's at its start pose, grown by `clearance`, or the
  /// robot's own square of half-size `clearance` when the grasp is unknown) can move along
  /// unit `heading` before a hit reading enters it [m]; +infinity when none does, 0 when a
  /// point within the clearance lies on the side the heading moves towards.
  static double free_length(const std::vector<RangeReading>& readings, const Eigen::Vector2d& heading,
                            const Grasp& grasp, double clearance);
  /// The same from the hit points already placed in the footprint's frame (footprint_points).
  static double free_length(const std::vector<Eigen::Vector2d>& points, const Eigen::Vector2d& heading,
                            const Grasp& grasp, double clearance);
  /// The same with unit `h` already in the footprint's frame and `extent` the footprint's
  /// half-size grown by the clearance.
  static double free_length_in_frame(const std::vector<Eigen::Vector2d>& points, const Eigen::Vector2d& h,
                                     const Eigen::Vector2d& extent);
  /// free_length_in_frame(points, h, extent) >= length, for length > 0, without finding the
  /// free length: the first point that stops the box short of `length` ends the search.
  static bool free_at_least(const std::vector<Eigen::Vector2d>& points, const Eigen::Vector2d& h,
                            const Eigen::Vector2d& extent, double length);
  /// The footprint's half-size grown by `clearance`: the payload's from the grasp, or none when
  /// the grasp is unknown (the robot's own square).
  static Eigen::Vector2d footprint_extent(const Grasp& grasp, double clearance);
  /// Each hit reading's point relative to the footprint's centre, in the footprint's frame.
  static std::vector<Eigen::Vector2d> footprint_points(const std::vector<RangeReading>& readings, const Grasp& grasp);
  static void footprint_points(const std::vector<RangeReading>& readings, const Grasp& grasp,
                               std::vector<Eigen::Vector2d>& points);
  /// The fraction of the corridor that the footprint (grown by `clearance`) sweeps along unit
  /// `heading` over `length` metres that the robot sees past the payload's box, from its grasp
  /// (points sampled on a grid); 1 when the grasp is unknown.
  static double corridor_visibility(const Eigen::Vector2d& heading, const Grasp& grasp, double clearance,
                                    double length);

 private:
  // defer: the payload's translation at this robot, from its own velocity and compass.
  void track_team_translation(const AvoidanceInput& in, double h);
  // The choice of heading and speed from this scan's points: mode_, want_, speed_fraction_, side_.
  void decide(const AvoidanceInput& in, const Eigen::Vector2d& d, double v, double home, const Grasp& grasp);

  GapGains gains_;
  double step_ = 0.0;    // between candidate headings [rad]
  int candidates_ = 1;   // on each side of d
  std::vector<Eigen::Vector2d> turns_;  // cos and sin of each candidate's angle, j * step_ for j from -candidates_
  double chosen_ = 0.0;   // the heading tracked, relative to d [rad]
  int side_ = 0;          // +1 passing obstacles to the left, -1 to the right, 0 not chosen
  double lateral_ = 0.0;  // own sideways velocity, low-passed [m/s]
  double forward_ = 0.0;  // own velocity along d, low-passed [m/s]
  double lead_turn_ = 0.0;  // the leader's added turn, integrated [rad]
  Eigen::Vector2d velocity_lp_ = Eigen::Vector2d::Zero(), velocity_lp2_ = Eigen::Vector2d::Zero();
  Eigen::Vector2d team_translation_ = Eigen::Vector2d::Zero();  // what a deferring robot follows [m/s]
  double angle_lp_ = 0.0, omega_ = 0.0;  // own compass's angle low-passed [rad], the team's turn rate [rad/s]
  bool rate_started_ = false;
  double sight_ = -1.0;     // set_sight
  double weight_ = 1.0;     // how much the robot's own choice counts against the team's motion (defer)
  double free_for_ = 0.0; // time the way home has been free [s]
  double still_for_ = 0.0;  // time the own velocity has stayed under a tenth of v_des, not free (agree) [s]
  double stood_for_ = 0.0;  // time the followed translation has stayed under a tenth of v_des (restart) [s]
  double t_prev_ = 0.0;
  bool started_ = false;
  bool moved_ = false;      // the team's translation has once reached half of v_des (defer)
  bool decided_ = false;
  double t_decided_ = 0.0;      // [s]
  int mode_ = Free;             // of the last decision
  double want_ = 0.0;           // the heading decided, relative to d [rad] (Free: home, as it moves)
  double speed_fraction_ = 1.0; // of v decided
  std::vector<Eigen::Vector2d> points_;  // scratch: this tick's sensed points in the footprint's frame
};

}  // namespace carry::agents
