#include "agents/escape_law.h"

#include <algorithm>
#include <cmath>

#include "agents/rotated.h"

namespace carry::agents {

namespace {

constexpr double kSlow = 0.2;        // own speed under this fraction of v_des: not getting on
constexpr double kSpeedTau = 1.0;    // [s] low-pass of the own speed
constexpr double kBand = 0.2;        // [m] on the goal line for the first side
constexpr double kMinLeg = 0.5;      // [m] sideways before the way ahead may end the leg
constexpr double kJoin = 0.3;        // backing at this fraction of v_des: the team escapes

}  // namespace

const ParamTable& EscapeLaw::table() {
  static const ParamTable t = [] {
    ParamTable t = GapLaw::table();
    // Not `defer`: a robot that follows the team's motion keeps a backing team backing, and the
    // rule of joining a team that backs starts the next escape (a 37 m retreat on a tuning
    // course, 0-10 % of the tuning courses reached: docs/obstacles.md).
    // Nor `restart`, which only acts on a deferring robot.
    t.erase(std::remove_if(t.begin(), t.end(),
                           [](const ParamSpec& s) { return s.key == "defer" || s.key == "restart"; }),
            t.end());
    t.push_back({"stall_time", "s", ParamRange::positive(), {4.0},
                 "own progress under a fifth of v_des this long: back off"});
    t.push_back({"back", "m", ParamRange::positive(), {1.0}, "backed off against the task's heading after a stall"});
    t.push_back({"sweep", "m", ParamRange::positive(), {3.0},
                 "the first sideways leg; each later one, the other way, this much longer"});
    t.push_back({"pass", "m", ParamRange::non_negative(), {3.0},
                 "beyond the stall point along the goal line before rejoining it"});
    return t;
  }();
  return t;
}

EscapeLaw::EscapeLaw(const Params& params)
    : params_(gap_params(params)), gap_(params_), leg_(params_) { set_params(params); }

Params EscapeLaw::gap_params(const Params& p) {
  Params g = p;
  g.set("defer", 0.0);  // not one of this law's keys (table())
  g.set("restart", 0.0);
  return g;
}

void EscapeLaw::set_params(const Params& p) {
  params_ = gap_params(p);
  gap_.set_params(params_);
  gains_ = {p.number("stall_time"), p.number("back"), p.number("sweep"), p.number("pass")};
}

const char* EscapeLaw::mode_name(int mode) const {
  switch (mode) {
    case Back: return "back";
    case Along: return "along";
    default: return gap_.mode_name(mode);
  }
}

void EscapeLaw::start_escape(const AvoidanceInput& in, const Eigen::Vector2d& d) {
  ++escapes_;
  if (first_side_ == 0)  // towards the goal line when off it, else to the right
    first_side_ = in.line_offset > kBand ? -1 : in.line_offset < -kBand ? 1 : -1;
  side_ = escapes_ % 2 == 1 ? first_side_ : -first_side_;
  stall_progress_ = odometry_.dot(d);
  leg_start_ = odometry_;
  slow_for_ = 0.0;
  speed_ = 0.0;
  started_escape_at_ = in.t;
  phase_ = Backing;
  leg_ = GapLaw(params_);  // a fresh gap law for the leg: its heading and side start from the leg's
}

AvoidanceCommand EscapeLaw::act(const AvoidanceInput& in) {
  const double v = in.target_velocity.norm();
  const double h = started_ ? std::max(0.0, in.t - t_prev_) : 0.0;
  started_ = true;
  t_prev_ = in.t;
  odometry_ += h * in.velocity;
  if (!(v > 0.0)) return gap_.act(in);  // past the last goal line: nothing to escape
  const Eigen::Vector2d d = in.target_velocity / v, n(-d.y(), d.x());
  // Progress along the way this phase goes, from the own velocity low-passed: welded robots
  // read it alike whatever the team's slow turn adds to each one's speed.
  const Eigen::Vector2d way = phase_ == Backing ? Eigen::Vector2d(-d) : phase_ == Sideways ? Eigen::Vector2d(side_ * n) : d;
  const double blend = h > 0.0 ? std::min(1.0, h / kSpeedTau) : 1.0;
  speed_ += blend * (in.velocity.dot(way) - speed_);
  backward_ += blend * (in.velocity.dot(-d) - backward_);
  slow_for_ = speed_ < kSlow * v ? slow_for_ + h : 0.0;
  if (slow_for_ >= gains_.stall_time) {
    start_escape(in, d);  // stalled in any phase: the next escape
  } else if ((phase_ == Track || phase_ == Passing) && backward_ > kJoin * v && started_escape_at_ < in.t - 1.0) {
    start_escape(in, d);  // the team backs off: a robot that did not see the stall joins it
  }

  AvoidanceInput leg = in;
  leg.line_offset = 0.0;  // a leg's way home is straight along it
  if (phase_ == Backing) {
    if ((odometry_ - leg_start_).dot(-d) >= gains_.back) {
      phase_ = Sideways;
      leg_start_ = odometry_;
      leg_ = GapLaw(params_);
      slow_for_ = speed_ = 0.0;
    } else {
      leg.target_velocity = -in.target_velocity;
      AvoidanceCommand c = leg_.act(leg);
      c.mode = Back;
      return c;
    }
  }
  if (phase_ == Sideways) {
    const double gone = (odometry_ - leg_start_).dot(side_ * n);
    bool ahead_free = false;
    if (in.new_scan && gone >= kMinLeg) {
      Grasp grasp = *in.grasp;
      if (gap_.uses_compass() && in.has_rotation)
        grasp.offset = rotated(grasp.offset, in.rotation), grasp.angle += in.rotation;
      ahead_free = GapLaw::free_length(*in.readings, d, grasp, params_.number("clearance")) >= params_.number("lookahead");
    }
    if (ahead_free) {
      phase_ = Passing;
      held_offset_ = in.line_offset;
    } else if (gone >= gains_.sweep * escapes_) {
      phase_ = Track;
    } else {
      leg.target_velocity = side_ * v * n;
      AvoidanceCommand c = leg_.act(leg);
      c.mode = Along;
      return c;
    }
  }
  if (phase_ == Passing && odometry_.dot(d) >= stall_progress_ + gains_.pass) phase_ = Track;
  if (phase_ == Passing) {  // the way home held beside the goal line until past the stall point
    AvoidanceInput pass = in;
    pass.line_offset = in.line_offset - held_offset_;
    return gap_.act(pass);
  }
  return gap_.act(in);
}

}  // namespace carry::agents
