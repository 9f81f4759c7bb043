#pragma once
// The escape law (`avoidance.law: escape`): the gap law (gap_law.h) with a way out of the
// traps it stalls in, the paper's "local minima". Each robot, from its own velocity, clock,
// odometry, compass and scan alone:
//
//   track  the gap law on the task;
//   back   when its own velocity along the way it goes (low-passed over 1 s) has stayed
//          under a fifth of v_des for `stall_time`, or when, tracking, it finds itself
//          backing at 0.3 v_des (its teammates escaping): back off `back` metres against the
//          task's heading (own odometry);
//   along  then go sideways, at right angles to the task's heading (the gap law steering
//          round what it sees on the way), until the way ahead is free for `lookahead`
//          from the footprint or `sweep` metres are gone; each later escape goes the other
//          way and one `sweep` further (a widening search, as a Bug robot that follows a
//          boundary both ways);
//   pass   the gap law again, its way home held at the offset from the goal line where the
//          sideways leg ended, until the robot is `pass` metres beyond the point where it
//          stalled along the line (Bug's leave and rejoin rule on the goal line); then track.
//
// Teammates agree without a message: welded, they stall together (their own progress falls
// together; one that misses it joins when the team backs), back off and go sideways by
// their own odometry alike (the same under translation), take the first side from the goal-line offset every robot reads alike (the
// payload centre's with a compass; towards the line when more than 0.2 m off it, else to
// the right), and count their escapes alike. What they do not share is what they see: a
// robot that sees the way ahead free ends its sideways leg, and a teammate that does not
// follows through its own velocity (the gap law's rule).

#include "agents/avoidance_law.h"
#include "agents/gap_law.h"

namespace carry::agents {

struct EscapeGains {
  double stall_time = 4.0;  ///< [s] own progress under v_des / 5 this long: a stall, > 0
  double back = 1.0;        ///< [m] backed off after a stall, > 0
  double sweep = 3.0;       ///< [m] the first sideways leg; each later one this much longer, > 0
  double pass = 3.0;        ///< [m] beyond the stall point along the line before rejoining it, >= 0
};

class EscapeLaw : public AvoidanceLaw {
 public:
  enum Mode { Back = 4, Along = 5 };  // 0-3: the gap law's (track and pass)

  /// The gap law's keys and stall_time, back, sweep, pass.
  static const ParamTable& table();
  explicit EscapeLaw(const Params& params);
  std::unique_ptr<AvoidanceLaw> clone() const override { return std::make_unique<EscapeLaw>(*this); }
  AvoidanceCommand act(const AvoidanceInput& in) override;
  void set_params(const Params& params) override;
  const char* mode_name(int mode) const override;
  bool reads_scan(bool new_scan) const override {
    return new_scan || gap_.reads_scan(new_scan) || leg_.reads_scan(new_scan);
  }
  bool uses_compass() const override { return gap_.uses_compass(); }

  enum Phase { Track, Backing, Sideways, Passing };
  Phase phase() const { return phase_; }
  int escapes() const { return escapes_; }

 private:
  void start_escape(const AvoidanceInput& in, const Eigen::Vector2d& d);

  // The gap law's parameters from this law's: every key of GapLaw::table().
  static Params gap_params(const Params& p);

  Params params_;  // the gap law's (gap_params)
  GapLaw gap_;  // tracking and passing
  GapLaw leg_;  // backing off and going sideways, fresh for each leg
  EscapeGains gains_;
  Phase phase_ = Track;
  Eigen::Vector2d odometry_ = Eigen::Vector2d::Zero();  // own, integrated from own velocity [m]
  Eigen::Vector2d leg_start_ = Eigen::Vector2d::Zero();
  double speed_ = 0.0;        // own velocity along the phase's way, low-passed [m/s]
  double backward_ = 0.0;     // own velocity against the task's heading, low-passed [m/s]
  double started_escape_at_ = -1e9;  // [s]
  double slow_for_ = 0.0;     // time the low-passed speed has been under v_des / 5 [s]
  double stall_progress_ = 0.0;  // along the task's heading where the last stall was [m]
  double held_offset_ = 0.0;  // the goal-line offset the pass holds [m]
  int side_ = -1;             // of the current sideways leg: +1 left of the task's heading
  int first_side_ = 0;        // of the first escape, 0 before it
  int escapes_ = 0;
  double t_prev_ = 0.0;
  bool started_ = false;
};

}  // namespace carry::agents
