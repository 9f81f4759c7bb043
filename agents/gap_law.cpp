#include "agents/gap_law.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>

#include "agents/rotated.h"


namespace carry::agents {

namespace {

constexpr double kStep = 5.0 * M_PI / 180.0;    // candidate spacing
constexpr double kStopFraction = 0.25;         // blocked: speed falls to zero at this fraction of lookahead
constexpr double kNone = 1e9;                  // no free heading on a side
constexpr double kTie = 30.0 * M_PI / 180.0;    // turns closer than this: the fixed rule decides
constexpr double kYield = 0.1;                 // sideways speed, over v_des, that shows the team's way
constexpr double kLateralTau = 1.0;            // [s] low-pass of the own sideways velocity
constexpr double kBand = 0.2;                  // [m] on the goal line for the side rule
constexpr double kRelease = 2.0;               // [s] free this long: the side is forgotten
constexpr double kTurnRate = 20.0 * M_PI / 180.0;  // [rad/s] the tracked heading's turn rate
constexpr double kFollowSpeed = 0.3;           // over v_des: slower, the own velocity's heading is not followed
constexpr double kDeferFloor = 0.1;            // the least weight of a robot's own choice: a team of blind robots still moves
constexpr double kDeferTau = 0.5;              // [s] each of the two low-passes of what a deferring robot follows
constexpr double kDeferStart = 0.5;            // over v_des: the team's translation first this fast, a deferring robot follows it
constexpr double kSlideSpeed = 0.5;            // over v_des: a robot blocked slower than this slides (slide), at this speed
constexpr int kSlideSteps = 9;                 // slide: headings from 90 degrees in kStep, round to 135
constexpr double kStill = 0.1;                 // over v_des: own velocity under this, the team stands (agree)

}  // namespace

const ParamTable& GapLaw::table() {
  static const ParamTable t = {
      {"clearance", "m", ParamRange::positive(), {0.15}, "margin kept around the team's footprint"},
      {"lookahead", "m", ParamRange::positive(), {3.0}, "free length a heading needs ahead"},
      {"max_turn_deg", "deg", {0.0, 90.0, true, true}, {80.0}, "the farthest heading from the task's"},
      {"return_gain", "1/s", ParamRange::non_negative(), {0.05}, "back to the goal line when clear"},
      {"heading_hold", "1/s", ParamRange::non_negative(), {0.0},
       "with the robot's own compass: turn the team back to its starting angle at this rate, footprint at the "
       "angle it has, the centre's goal-line offset, the other side when blocked; 0: off"},
      {"follow", "", {0.0, 1.0, false, true}, {0.0},
       "a robot whose way home is clear bends it this fraction towards the team's heading from its own "
       "velocity; 0: off"},
      {"lead", "1/s", ParamRange::non_negative(), {0.0},
       "a robot turning the team round an obstacle adds the integral, at this rate, of the team's heading "
       "falling short of its choice; 0: off"},
      {"slide", "m", ParamRange::non_negative(), {0.0},
       "blocked on its side within max_turn, slide at half speed along the freest heading from 90 to 135 deg "
       "on that side when it is free this far; 0: off"},
      {"agree", "s", ParamRange::non_negative(), {0.0},
       "going round or blocked while its own velocity stays under a tenth of v_des this long, take the side "
       "towards the goal line (the same for every robot) while the team stands; 0: off"},
      {"defer", "", {0.0, 1.0, false, true}, {0.0},
       "a robot that sees less than this fraction of the corridor ahead past the payload (its ring seeing the "
       "team) tracks the team's motion from its own velocity, by as much as it is blind; 0: off"},
      {"restart", "s", ParamRange::non_negative(), {0.0},
       "a deferring robot whose team has stood this long stops following it, as before the team first moved, "
       "until the team moves at half of v_des again; 0: off"},
  };
  return t;
}

void GapLaw::set_params(const Params& p) {
  const GapGains g = {p.number("clearance"), p.number("lookahead"), p.number("max_turn_deg"), p.number("return_gain"),
                      p.number("heading_hold"), p.number("follow"), p.number("lead"), p.number("defer"),
                      p.number("slide"), p.number("agree"), p.number("restart")};
  // What a deferring robot follows is the payload's translation, its turn taken out by the
  // compass; followed with the turn, the team's turn would be sustained and grow.
  if (g.defer > 0.0 && !(g.heading_hold > 0.0))
    throw std::invalid_argument("defer needs heading_hold > 0 (the robot's compass takes the team's turn out of what it follows)");
  if (g.restart > 0.0 && !(g.defer > 0.0))
    throw std::invalid_argument("restart needs defer > 0 (it releases a deferring robot from following a team that stands)");
  gains_ = g;
  candidates_ = std::max(1, static_cast<int>(std::floor(gains_.max_turn_deg * M_PI / 180.0 / kStep + 1e-9)));
  step_ = gains_.max_turn_deg * M_PI / 180.0 / candidates_;
  // Every scan tests the same candidate angles: their cosines and sines once, the values
  // rotated() would compute.
  turns_.clear();
  for (int j = -candidates_; j <= candidates_; ++j) turns_.emplace_back(std::cos(j * step_), std::sin(j * step_));
}

const char* GapLaw::mode_name(int mode) const {
  switch (mode) {
    case Free: return "free";
    case Left: return "left";
    case Right: return "right";
    default: return "blocked";
  }
}


void GapLaw::track_team_translation(const AvoidanceInput& in, double h) {
  // The payload's translation at this robot: its own velocity less its point's velocity in the
  // team's turn, omega from its own compass (a noisy angle: the rate of a low-passed angle,
  // low-passed again), and the velocity through the same two stages so that both lag alike.
  const double a = h > 0.0 ? std::min(1.0, h / kDeferTau) : 1.0;
  Eigen::Vector2d turn_velocity = Eigen::Vector2d::Zero();
  if (in.has_rotation) {
    if (!rate_started_) angle_lp_ = in.rotation, rate_started_ = true;
    const double ahead = std::remainder(in.rotation - angle_lp_, 2.0 * M_PI);  // of the low-passed angle
    angle_lp_ += a * ahead;
    omega_ += a * (ahead / kDeferTau - omega_);
    const Eigen::Vector2d r = in.grasp->known ? rotated(in.grasp->offset, in.rotation) : Eigen::Vector2d::Zero();
    turn_velocity = omega_ * Eigen::Vector2d(-r.y(), r.x());
  }
  velocity_lp_ += a * (in.velocity - velocity_lp_);
  velocity_lp2_ += a * (velocity_lp_ - velocity_lp2_);
  team_translation_ = velocity_lp2_ - turn_velocity;
}

void GapLaw::decide(const AvoidanceInput& in, const Eigen::Vector2d& d, double v, double home, const Grasp& grasp) {
  const double since = decided_ ? std::max(0.0, in.t - t_decided_) : 0.0;
  t_decided_ = in.t;
  const bool hold = gains_.heading_hold > 0.0 && in.has_rotation;
  // The sensed points in the footprint's frame, once per scan: every candidate heading tests them.
  footprint_points(*in.readings, grasp, points_);
  if (gains_.defer > 0.0) {  // a ring that sees through the team has nothing hidden from it
    const double seen = sight_ >= 0.0     ? sight_
                        : in.team_in_view ? corridor_visibility(d, grasp, gains_.clearance, gains_.lookahead)
                                          : 1.0;
    weight_ = std::clamp((seen - gains_.defer) / (1.0 - gains_.defer), kDeferFloor, 1.0);
  }
  // free_length(points_, u, grasp, clearance) for a heading u, with the turn into the footprint's
  // frame taken once per scan instead of once per candidate; and whether it reaches lookahead.
  const double c = std::cos(-grasp.angle), s = std::sin(-grasp.angle);
  const Eigen::Vector2d extent = footprint_extent(grasp, gains_.clearance);
  const auto in_frame = [&](const Eigen::Vector2d& u) { return rotated(u, c, s); };
  const auto free_at = [&](double a) { return free_length_in_frame(points_, in_frame(rotated(d, a)), extent); };
  const auto candidate = [&](int j) {  // rotated(d, j * step_), in the footprint's frame
    const Eigen::Vector2d& turn = turns_[j + candidates_];
    return in_frame(rotated(d, turn.x(), turn.y()));
  };
  const auto open_at = [&](int j) { return free_at_least(points_, candidate(j), extent, gains_.lookahead); };

  want_ = home;
  speed_fraction_ = 1.0;
  if (free_at_least(points_, in_frame(rotated(d, home)), extent, gains_.lookahead)) {
    mode_ = Free;
    free_for_ += since;
    still_for_ = 0.0;
    if (free_for_ > kRelease) side_ = 0;
    return;
  }
  free_for_ = 0.0;
  // The nearest free heading on each side of home (1: left, a > home; 0: right), searched
  // outward from home. Only a side with none needs its headings' free lengths (below).
  const auto side_of = [&](double a) { return a == home ? -1 : a > home ? 1 : 0; };
  double nearest[2] = {kNone, kNone};
  for (int j = -candidates_; j <= candidates_; ++j)
    if (side_of(j * step_) == 1 && open_at(j)) {
      nearest[1] = j * step_;
      break;
    }
  for (int j = candidates_; j >= -candidates_; --j)
    if (side_of(j * step_) == 0 && open_at(j)) {
      nearest[0] = j * step_;
      break;
    }
  const bool open[2] = {nearest[0] != kNone, nearest[1] != kNone};
  // The team standing while robots go round: the fixed rule's side, every robot's alike.
  if (gains_.agree > 0.0) {
    still_for_ = std::hypot(forward_, lateral_) < kStill * v ? still_for_ + since : 0.0;
    if (still_for_ >= gains_.agree) side_ = in.line_offset < -kBand ? 1 : -1;
  }
  // Which way the team already goes: followed by a robot that has not chosen, and by
  // one that chose the other way if it sees that way open (the team agrees through
  // the payload's motion, not by messages).
  const int team = lateral_ > kYield * v ? 1 : lateral_ < -kYield * v ? -1 : 0;
  if (team != 0 && team != side_ && open[team > 0]) side_ = team;
  if (side_ == 0) {
    const double turn_left = open[1] ? nearest[1] - home : kNone, turn_right = open[0] ? home - nearest[0] : kNone;
    // A clearly shorter way round; else towards the goal line, or to the right on it.
    side_ = turn_left + kTie < turn_right    ? 1
            : turn_right + kTie < turn_left  ? -1
            : in.line_offset < -kBand        ? 1
                                             : -1;
  }
  // Blocked on the side chosen while the other is open: go round the other way. Robots
  // that see the same points switch alike; one that does not follows the team's motion.
  if (hold && !open[side_ > 0 ? 1 : 0] && open[side_ > 0 ? 0 : 1]) side_ = -side_;
  const int k = side_ > 0 ? 1 : 0;
  if (open[k]) {
    want_ = nearest[k];
    mode_ = side_ > 0 ? Left : Right;
  } else {  // nothing free on our side: its freest heading, slowing to a stop before the obstacle
    double freest = home, most = -1.0;  // the first of the longest free lengths, right to left
    for (int j = -candidates_; j <= candidates_; ++j) {
      if (side_of(j * step_) != k) continue;
      const double f = free_length_in_frame(points_, candidate(j), extent);
      if (f > most) most = f, freest = j * step_;
    }
    want_ = freest;
    speed_fraction_ = std::clamp((most / gains_.lookahead - kStopFraction) / (1.0 - kStopFraction), 0.0, 1.0);
    mode_ = Blocked;
    if (gains_.slide > 0.0 && speed_fraction_ < kSlideSpeed) {
      // Too near to turn away within max_turn (its clearance crossed: every heading that
      // advances meets what is ahead), slide along it: the freest heading on our side from
      // square to the task's round to 135 degrees, if it is free for `slide` metres.
      double best = -1.0, best_a = 0.0;
      for (int j = 0; j <= kSlideSteps; ++j) {
        const double a = side_ * (0.5 * M_PI + j * kStep), f = free_at(a);
        if (f > best) best = f, best_a = a;
      }
      if (best >= gains_.slide) {
        want_ = best_a;
        speed_fraction_ = kSlideSpeed;
      }
    }
  }
}

AvoidanceCommand GapLaw::act(const AvoidanceInput& in) {
  AvoidanceCommand c;
  c.target_velocity = in.target_velocity;
  const double v = in.target_velocity.norm();
  if (!(v > 0.0)) return c;  // past the last goal line: nothing to steer
  const Eigen::Vector2d d = in.target_velocity / v, n(-d.y(), d.x());
  const double h = started_ ? std::max(0.0, in.t - t_prev_) : 0.0;
  started_ = true;
  t_prev_ = in.t;
  // The team's sideways motion as this robot feels it: its own velocity, low-passed.
  const double blend = h > 0.0 ? std::min(1.0, h / kLateralTau) : 1.0;
  lateral_ += blend * (in.velocity.dot(n) - lateral_);
  forward_ += blend * (in.velocity.dot(d) - forward_);
  if (gains_.defer > 0.0) track_team_translation(in, h);

  const double max_turn = candidates_ * step_;
  // The way home: back to the goal line at return_gain, the same for every robot.
  double home = std::clamp(std::atan2(-gains_.return_gain * in.line_offset, v), -max_turn, max_turn);
  // The team's heading as this robot's own velocity shows it (while it moves).
  const bool moving = std::hypot(forward_, lateral_) > kFollowSpeed * v && forward_ > 0.0;
  const double team = moving && (gains_.follow > 0.0 || gains_.lead > 0.0) ? std::atan2(lateral_, forward_) : 0.0;
  if (gains_.follow > 0.0 && moving)  // the way home bent towards it
    home = std::clamp(home + gains_.follow * (team - home), -max_turn, max_turn);
  // With a compass (heading_hold): the footprint where the payload has turned to.
  const bool hold = gains_.heading_hold > 0.0 && in.has_rotation;
  Grasp grasp = *in.grasp;
  if (hold) grasp.offset = rotated(grasp.offset, in.rotation), grasp.angle += in.rotation;
  if (in.new_scan || !decided_) decide(in, d, v, home, grasp);
  decided_ = true;
  // Between scans the decision stands; free, the way home is followed as it moves.
  double want = mode_ == Free ? home : want_;
  const double speed = v * speed_fraction_;
  c.mode = mode_;
  // A leader turning the team round an obstacle makes up for the robots that do not see it.
  if (gains_.lead > 0.0 && (mode_ == Left || mode_ == Right) && moving) {
    lead_turn_ += gains_.lead * (want - team) * h;
    lead_turn_ = std::clamp(lead_turn_, -max_turn - want, max_turn - want);
    want += lead_turn_;
  } else {
    lead_turn_ = 0.0;
  }
  // Turn at a bounded rate: a heading that jumps would jolt the team into rotating.
  chosen_ += std::clamp(want - chosen_, -kTurnRate * h, kTurnRate * h);
  c.target_velocity = speed * rotated(d, chosen_);
  // A robot blind to the way ahead tracks, by as much as it is blind, the team's motion as its
  // own velocity shows it: the team's velocity settles at the mean of the robots' choices
  // weighted by how much of the corridor each sees. Until the team has first moved there is
  // no motion to follow (the leaders alone would have to break the whole team's stiction).
  // The compass's hold below is every robot's, at full weight: followed, a turn would persist.
  if (gains_.defer > 0.0 && gains_.restart > 0.0) {  // a team that stopped: nothing to follow again
    stood_for_ = team_translation_.norm() < kStill * v ? stood_for_ + h : 0.0;
    if (stood_for_ >= gains_.restart - 1e-9) moved_ = false;
  }
  if (gains_.defer > 0.0 && !moved_) moved_ = team_translation_.norm() > kDeferStart * v;
  if (gains_.defer > 0.0 && weight_ < 1.0 && moved_) {
    c.target_velocity = weight_ * c.target_velocity + (1.0 - weight_) * team_translation_;
    // Its integrators and estimates held: what tracking the team's motion would teach them is
    // the lag of its own filters, and wound up they squeeze the payload against the others.
    c.hold = true;
    // Never faster than the task: a follower whose adaptive terms overshoot the floor's
    // friction would otherwise chase its own speed up.
    const double speed_followed = c.target_velocity.norm();
    if (speed_followed > v) c.target_velocity *= v / speed_followed;
  }
  if (hold) {
    // The team turned back to its starting angle: each robot adds its own point's velocity
    // of the rigid turn omega = -heading_hold * rotation about the payload's centre. Every
    // robot reads the same rotation, so the field is one rigid motion: nobody fights.
    const double omega = -gains_.heading_hold * in.rotation;
    const Eigen::Vector2d r = grasp.known ? grasp.offset : Eigen::Vector2d::Zero();
    c.target_velocity += omega * Eigen::Vector2d(-r.y(), r.x());
  }
  return c;
}

}  // namespace carry::agents
