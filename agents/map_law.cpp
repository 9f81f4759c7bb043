#include "agents/map_law.h"

#include <algorithm>
#include <cmath>

#include "agents/rotated.h"

namespace carry::agents {

namespace {

constexpr double kHalfSize = 40.0;    // [m] the grid spans +-this round the start: 80 m x 80 m
constexpr double kSelf = 0.2;         // [m] hits this near the payload's box may be the team's own (a rough grasp): not remembered
constexpr double kTieSide = 0.1;      // the side not preferred costs this much more a metre
constexpr double kAgreeSide = 1.0;    // and this much once the team has stood for `agree`
constexpr double kStill = 0.1;        // over v_des: own velocity under this, the team stands
constexpr double kVelocityTau = 1.0;  // [s] low-pass of the own velocity
constexpr double kSeeEvery = 0.5;     // [s] between scans whose rays mark what they passed
constexpr double kSightLength = 3.0;  // [m] of the planned path whose footprint's sight counts
constexpr double kPast = 1.0;         // [m] beyond where the team stood, along the line, before the plans end
constexpr double kTrailEvery = 0.5;   // [s] between the samples of the centre that `progress` compares
constexpr double kSlow = 0.25;        // of v_des x progress: gained less along the line, the team is slow

double angle_from_to(const Eigen::Vector2d& a, const Eigen::Vector2d& b) {
  return std::atan2(a.x() * b.y() - a.y() * b.x(), a.dot(b));
}

}  // namespace

const ParamTable& MapLaw::table() {
  static const ParamTable t = [] {
    ParamTable t = GapLaw::table();
    t.push_back({"cell", "m", ParamRange::positive(), {0.1}, "the side of a cell of the robot's own map of its hits"});
    t.push_back({"margin", "m", ParamRange::non_negative(), {0.05}, "kept round the payload's box by the plan"});
    t.push_back({"horizon", "m", ParamRange::positive(), {8.0},
                 "the plan's goal ahead along the goal line; the straight way home checked this far"});
    t.push_back({"replan", "s", ParamRange::positive(), {1.0}, "between plans"});
    t.push_back({"pursuit", "m", ParamRange::positive(), {1.5}, "along the planned path to the point steered at"});
    t.push_back({"stand", "s", ParamRange::non_negative(), {3.0},
                 "own velocity under a tenth of v_des this long: plan, until past; 0: whenever the way home is "
                 "blocked"});
    t.push_back({"progress", "s", ParamRange::non_negative(), {0.0},
                 "the payload's centre (own odometry) gained under a quarter of v_des x this along the line in "
                 "this long: plan, until past, as when the team stands; 0: off"});
    return t;
  }();
  return t;
}

MapLaw::MapLaw(const Params& params) : gap_(params) { set_params(params); }

void MapLaw::set_params(const Params& p) {
  gap_.set_params(p);
  const MapGains g = {p.number("cell"),    p.number("margin"), p.number("horizon"), p.number("replan"),
                      p.number("pursuit"), p.number("stand"),  p.number("progress")};
  if (g.cell != gains_.cell || g.margin != gains_.margin) map_.reset();  // another grid: what it held is forgotten
  gains_ = g;
  return_gain_ = p.number("return_gain");
  max_turn_ = p.number("max_turn_deg") * M_PI / 180.0;  // the gap law's candidates span exactly this
  agree_ = p.number("agree");
}

const char* MapLaw::mode_name(int mode) const { return mode == Planned ? "plan" : gap_.mode_name(mode); }

void MapLaw::remember(const AvoidanceInput& in, const Eigen::Vector2d& robot, double rotation) {
  const Grasp& grasp = *in.grasp;
  const Eigen::Vector2d box = grasp.known ? grasp.half_extents : Eigen::Vector2d::Zero();
  // What the rays passed through is seen (every half second: the costly part); a ray the team
  // ends (the self filter drops its hit, not its distance) sees up to the team, no further.
  const bool follow_rays = in.t >= t_seen_ + kSeeEvery - 1e-9;
  if (follow_rays) t_seen_ = in.t;
  for (const RangeReading& r : *in.readings) {
    const Eigen::Vector2d p = robot + r.distance * r.direction;
    if (follow_rays) map_->see(robot, p);
    if (!r.hit) continue;
    const Eigen::Vector2d q = rotated(p - centre_, -(grasp.angle + rotation));  // in the payload's frame
    if (std::abs(q.x()) <= box.x() + kSelf && std::abs(q.y()) <= box.y() + kSelf) continue;
    map_->mark(p);
  }
}

double MapLaw::path_sight(const AvoidanceInput& in, const std::vector<Eigen::Vector2d>& path) const {
  // The footprint's points (a 5 x 3 grid over the box) at every half metre of the path's first
  // kSightLength metres, those not under the payload now: the fraction of them seen.
  const Grasp& grasp = *in.grasp;
  const double angle = grasp.angle + (in.has_rotation ? in.rotation : 0.0);
  const Eigen::Vector2d box =
      (grasp.known ? grasp.half_extents : Eigen::Vector2d::Zero()) + Eigen::Vector2d::Constant(gains_.margin);
  int seen = 0, counted = 0;
  double along = 0.0, next = 0.5;
  for (std::size_t k = 1; k < path.size() && next <= kSightLength; ++k) {
    along += (path[k] - path[k - 1]).norm();
    if (along < next) continue;
    next += 0.5;
    for (int i = 0; i < 5; ++i)
      for (int j = 0; j < 3; ++j) {
        const Eigen::Vector2d p = path[k] + rotated({box.x() * (i / 2.0 - 1.0), box.y() * (j - 1.0)}, angle);
        const Eigen::Vector2d q = rotated(p - centre_, -angle);
        if (std::abs(q.x()) <= box.x() && std::abs(q.y()) <= box.y()) continue;  // under the payload now
        ++counted;
        seen += map_->seen(p) ? 1 : 0;
      }
  }
  return counted > 0 ? static_cast<double>(seen) / counted : 1.0;
}

void MapLaw::plan(const AvoidanceInput& in, const Eigen::Vector2d& d, const Eigen::Vector2d& home) {
  t_planned_ = in.t;
  planned_ = false;
  if (map_->occupied_cells() == 0 || map_->clear(centre_, centre_ + gains_.horizon * home)) return;
  // The goal line through the foot of the point whose offset the robot knows: the payload's
  // centre with a compass (AvoidanceInput::line_offset), else the robot itself.
  const Eigen::Vector2d n(-d.y(), d.x());
  const Eigen::Vector2d own = odometry_ + (in.grasp->known ? in.grasp->offset : Eigen::Vector2d::Zero());
  const Eigen::Vector2d from = gap_.uses_compass() && in.has_rotation ? centre_ : own;
  // Ways round alike in length go to the right of the line, whatever the offset (a rule with a
  // threshold flips where the team stands on it); firmly once the team has stood for `agree`.
  const double side = agree_ > 0.0 && still_for_ >= agree_ ? kAgreeSide : kTieSide;
  const auto path = map_->plan(centre_, from - in.line_offset * n, d, gains_.horizon, side);
  if (path.size() < 2) return;  // nothing found: the gap law alone
  Eigen::Vector2d target = path.back();
  double along = 0.0;
  for (std::size_t k = 1; k < path.size(); ++k) {
    along += (path[k] - path[k - 1]).norm();
    if (along >= gains_.pursuit) {
      target = path[k];
      break;
    }
  }
  const Eigen::Vector2d w = target - centre_;
  if (!(w.norm() > 1e-9)) return;
  steer_ = w.normalized();
  sight_ = path_sight(in, path);
  planned_ = true;
}

bool MapLaw::slow(double t, const Eigen::Vector2d& d, double v) {
  if (t >= t_trail_ + kTrailEvery - 1e-9) {
    trail_.push_back(centre_);
    t_trail_ = t;
  }
  // The window is full once its oldest sample is `progress` seconds old (one interval at least).
  const auto full = std::max<std::size_t>(2, static_cast<std::size_t>(std::lround(gains_.progress / kTrailEvery)) + 1);
  while (trail_.size() > full) trail_.pop_front();
  return trail_.size() == full && (centre_ - trail_.front()).dot(d) < kSlow * v * gains_.progress;
}

AvoidanceCommand MapLaw::act(const AvoidanceInput& in) {
  const double h = started_ ? std::max(0.0, in.t - t_prev_) : 0.0;
  started_ = true;
  t_prev_ = in.t;
  odometry_ += h * in.velocity;
  velocity_lp_ += (h > 0.0 ? std::min(1.0, h / kVelocityTau) : 1.0) * (in.velocity - velocity_lp_);
  const Grasp& grasp = *in.grasp;
  const double rotation = in.has_rotation ? in.rotation : 0.0;
  const Eigen::Vector2d arm = grasp.known ? grasp.offset : Eigen::Vector2d::Zero();
  const Eigen::Vector2d robot = odometry_ + arm;  // from the payload centre's start
  centre_ = robot - rotated(arm, rotation);
  if (!map_) {
    const Eigen::Vector2d box = grasp.known ? grasp.half_extents : Eigen::Vector2d::Zero();
    map_.emplace(gains_.cell, kHalfSize, box + Eigen::Vector2d::Constant(gains_.margin), grasp.angle);
  }
  if (in.new_scan) remember(in, robot, rotation);

  const double v = in.target_velocity.norm();
  AvoidanceInput inner = in;
  Eigen::Vector2d dir = Eigen::Vector2d::Zero();
  if (v > 0.0) {
    const Eigen::Vector2d d = in.target_velocity / v;
    still_for_ = velocity_lp_.norm() < kStill * v ? still_for_ + h : 0.0;
    const bool stands = gains_.stand > 0.0 && still_for_ >= gains_.stand - 1e-9;
    if (!escaping_ && (stands || (gains_.progress > 0.0 && slow(in.t, d, v)))) {
      escaping_ = true;  // the team stands, or slides along a wall: plan from now on
      stood_at_ = centre_.dot(d);
      t_planned_ = -1e9;
      trail_.clear();  // a new window once past
    }
    const double home = std::clamp(std::atan2(-return_gain_ * in.line_offset, v), -max_turn_, max_turn_);
    if ((gains_.stand == 0.0 || escaping_) && in.t >= t_planned_ + gains_.replan - 1e-9) {
      plan(in, d, rotated(d, home));
      if (!planned_ && centre_.dot(d) >= stood_at_ + kPast) escaping_ = false;  // the way home clear, and past
    }
    dir = d;
    if (planned_) {  // the plan's way is the task, straight along it
      dir = steer_;
      inner.target_velocity = v * steer_;
      inner.line_offset = 0.0;
    }
  } else {
    planned_ = escaping_ = false;
    trail_.clear();
  }
  // The gap law's heading kept where it points while the direction it is given turns.
  if (!dir.isZero() && !given_.isZero()) gap_.rebase(angle_from_to(given_, dir));
  if (!dir.isZero()) given_ = dir;
  gap_.set_sight(planned_ ? sight_ : -1.0);
  AvoidanceCommand c = gap_.act(inner);
  if (planned_ && c.mode == GapLaw::Free) c.mode = Planned;
  return c;
}

}  // namespace carry::agents
