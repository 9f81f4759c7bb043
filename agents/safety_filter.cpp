#include "agents/safety_filter.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <stdexcept>

namespace carry::agents {

namespace {

constexpr double kSlack = 1e-12;  // [m/s] a constraint met to rounding is met

bool breaks(const VelocityConstraint& c, const Eigen::Vector2d& v) { return c.u.dot(v) > c.bound + kSlack; }

// Whether v meets every constraint, the one that broke the last test (`last_broken`, set here)
// tried first: candidates near one another mostly break the same one, so a test is one
// comparison instead of up to n (a team pressed against a wall by a push it cannot see, every
// candidate breaking one, was n^3). The order of the tests does not change the answer.
bool meets(const std::vector<VelocityConstraint>& cs, const Eigen::Vector2d& v, std::size_t& last_broken) {
  if (last_broken < cs.size() && breaks(cs[last_broken], v)) return false;
  for (std::size_t k = 0; k < cs.size(); ++k)
    if (breaks(cs[k], v)) {
      last_broken = k;
      return false;
    }
  return true;
}

// Every hit's constraint for the robot's own point, none dropped.
std::vector<VelocityConstraint> point_constraints(const std::vector<RangeReading>& readings, double age, double speed,
                                                  const SafetyGains& g) {
  std::vector<VelocityConstraint> cs;
  cs.reserve(readings.size());
  for (const auto& r : readings)
    if (r.hit) cs.push_back({r.direction, g.rate * (r.distance - speed * std::max(0.0, age) - g.margin)});
  return cs;
}

}  // namespace

const ParamTable& safety_filter_table() {
  static const ParamTable t = {
      {"enabled", "", {0.0, 1.0}, {0.0}, "wrap the avoidance law: each robot filters the velocity it tracks", false,
       false, ParamKind::Boolean},
      {"margin", "m", ParamRange::non_negative(), {0.1}, "clearance kept between the team's footprint and each hit"},
      {"rate", "1/s", ParamRange::positive(), {1.0}, "how fast a clearance may close towards the margin"},
      {"brake", "N s/m", ParamRange::non_negative(), {0.0},
       "force per m/s by which the robot's own velocity breaks a barrier, against it; 0: only the tracked "
       "velocity is filtered"},
      {"brake_integral", "N/m", ParamRange::non_negative(), {0.0},
       "force per metre of the breach's integral while the own velocity keeps breaking a barrier (reset once none "
       "is): holds a push the robot cannot see; 0: none"},
      {"speed_limit", "v_des", ParamRange::non_negative(), {0.0},
       "the own speed beyond this multiple of the task's v_des is braked as a breach (with brake and "
       "brake_integral); 0: none"},
  };
  return t;
}

Params safety_params(const Params& given) {
  Params p(safety_filter_table());
  for (const auto& [key, v] : given.entries()) p.set(key, v);
  check_params(safety_filter_table(), p, "avoidance.safety");
  if (const std::string why = safety_conflict(p); !why.empty()) throw std::invalid_argument("avoidance.safety: " + why);
  return p;
}

std::string safety_conflict(const Params& p) {
  if (p.number("speed_limit") > 0.0 && p.number("brake") == 0.0 && p.number("brake_integral") == 0.0)
    return "speed_limit needs brake or brake_integral > 0 (it is a barrier of the brake)";
  return "";
}

SafetyGains safety_gains(const Params& p) {
  return {p.number("margin"), p.number("rate"), p.number("brake"), p.number("brake_integral"),
          p.number("speed_limit")};
}

std::vector<VelocityConstraint> safety_constraints(const std::vector<RangeReading>& readings,
                                                   const Eigen::Vector2d& wanted, double age, double speed,
                                                   const SafetyGains& g) {
  return binding_constraints(point_constraints(readings, age, speed, g), wanted);
}

// With every bound >= 0 zero is safe, so the nearest safe velocity lies within |wanted| of
// wanted and |v| <= 2 |wanted|: a constraint whose bound is beyond that cannot bind.
std::vector<VelocityConstraint> binding_constraints(std::vector<VelocityConstraint> all, const Eigen::Vector2d& wanted) {
  for (const auto& c : all)
    if (c.bound < 0.0) return all;
  const double reach = 2.0 * wanted.norm();
  all.erase(std::remove_if(all.begin(), all.end(), [&](const VelocityConstraint& c) { return c.bound >= reach; }),
            all.end());
  return all;
}

std::vector<VelocityConstraint> all_footprint_constraints(const std::vector<RangeReading>& readings,
                                                          const Grasp& grasp, double turn, double age, double speed,
                                                          const SafetyGains& g,
                                                          const std::vector<double>& team_distance) {
  if (!grasp.known) return point_constraints(readings, age, speed, g);
  const double a = grasp.angle + turn, c = std::cos(a), s = std::sin(a);
  const double ct = std::cos(turn), st = std::sin(turn);
  const Eigen::Vector2d arm(ct * grasp.offset.x() - st * grasp.offset.y(), st * grasp.offset.x() + ct * grasp.offset.y());
  const Eigen::Vector2d& e = grasp.half_extents;
  std::vector<VelocityConstraint> cs;
  cs.reserve(readings.size());
  for (std::size_t j = 0; j < readings.size(); ++j) {
    const RangeReading& r = readings[j];
    if (!r.hit) continue;
    const Eigen::Vector2d w = arm + r.distance * r.direction;        // from the footprint's centre, world frame
    const Eigen::Vector2d q(c * w.x() + s * w.y(), -s * w.x() + c * w.y());  // in the footprint's frame
    const Eigen::Vector2d out(q.x() - std::clamp(q.x(), -e.x(), e.x()), q.y() - std::clamp(q.y(), -e.y(), e.y()));
    const double h = out.norm();
    if (h <= 0.0) {
      // Inside the assumed box. On a ray that meets the team: the team's range noise (kept by
      // TeamSilhouette when nearer than its tolerance), skipped. On any other: an obstacle that
      // the grasp's error (avoidance.grasp_error) draws inside, whose side of the box the
      // robot cannot tell; it keeps its own point off it along the ray, the hit's clearance
      // taken as minus its depth below the box's nearest face.
      if (j < team_distance.size() && team_distance[j] >= 0.0) continue;
      const double depth = std::min(e.x() - std::abs(q.x()), e.y() - std::abs(q.y()));
      cs.push_back({r.direction, g.rate * (-depth - speed * std::max(0.0, age) - g.margin)});
      continue;
    }
    const Eigen::Vector2d n(c * out.x() - s * out.y(), s * out.x() + c * out.y());  // back to the world frame
    cs.push_back({n / h, g.rate * (h - speed * std::max(0.0, age) - g.margin)});
  }
  return cs;
}

std::vector<VelocityConstraint> footprint_constraints(const std::vector<RangeReading>& readings, const Grasp& grasp,
                                                      double turn, const Eigen::Vector2d& wanted, double age,
                                                      double speed, const SafetyGains& g,
                                                      const std::vector<double>& team_distance) {
  return binding_constraints(all_footprint_constraints(readings, grasp, turn, age, speed, g, team_distance), wanted);
}

Eigen::Vector2d nearest_safe_velocity(const std::vector<VelocityConstraint>& cs, const Eigen::Vector2d& wanted) {
  std::size_t last_broken = 0;
  if (meets(cs, wanted, last_broken)) return wanted;
  // In the plane the nearest point of the feasible set lies on one constraint's line or at
  // the meeting of two: try each, keep the nearest that meets all.
  Eigen::Vector2d best = Eigen::Vector2d::Zero();
  double best_d = std::numeric_limits<double>::infinity();
  const auto consider = [&](const Eigen::Vector2d& v) {
    const double d = (v - wanted).squaredNorm();
    if (d < best_d && meets(cs, v, last_broken)) best = v, best_d = d;
  };
  for (const auto& c : cs) consider(wanted - (c.u.dot(wanted) - c.bound) * c.u);  // |u| = 1
  for (std::size_t i = 0; i < cs.size(); ++i)
    for (std::size_t j = i + 1; j < cs.size(); ++j) {
      const Eigen::Vector2d &a = cs[i].u, &b = cs[j].u;
      const double det = a.x() * b.y() - a.y() * b.x();
      if (std::abs(det) < 1e-12) continue;  // parallel lines do not meet
      consider({(cs[i].bound * b.y() - cs[j].bound * a.y()) / det, (a.x() * cs[j].bound - b.x() * cs[i].bound) / det});
    }
  return best_d < std::numeric_limits<double>::infinity() ? best : Eigen::Vector2d::Zero();
}

Eigen::Vector2d safe_velocity(const std::vector<RangeReading>& readings, const Eigen::Vector2d& wanted, double age,
                              double speed, const SafetyGains& g) {
  return nearest_safe_velocity(safety_constraints(readings, wanted, age, speed, g), wanted);
}

}  // namespace carry::agents
