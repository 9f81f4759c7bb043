#include "agents/team_silhouette.h"

#include <Eigen/Geometry>

#include <cmath>

namespace carry::agents {

namespace {

// Whether a hit ends within the assumed footprint grown by `reach`, the footprint turned by `turn`.
bool within_footprint(const RangeReading& r, const Grasp& grasp, double turn, double reach) {
  if (!grasp.known) return true;
  const Eigen::Vector2d arm = Eigen::Rotation2Dd(turn) * grasp.offset;
  const Eigen::Vector2d q = Eigen::Rotation2Dd(-(grasp.angle + turn)) * (arm + r.distance * r.direction);
  return std::abs(q.x()) <= grasp.half_extents.x() + reach && std::abs(q.y()) <= grasp.half_extents.y() + reach;
}

}  // namespace

void TeamSilhouette::restart(std::size_t rays) {
  scans_ = 0;
  sum_.assign(rays, 0.0);
  count_.assign(rays, 0);
  distance_.assign(rays, -1.0);
}

void TeamSilhouette::learn(const std::vector<RangeReading>& scan, const Grasp& grasp, double turn) {
  if (scan.size() != distance_.size()) restart(scan.size());
  if (learnt()) return;
  for (std::size_t j = 0; j < scan.size(); ++j)
    if (scan[j].hit && within_footprint(scan[j], grasp, turn, kReach)) sum_[j] += scan[j].distance, ++count_[j];
  if (++scans_ < kLearnScans) return;
  // A ray is the team's when it met the team in most of the scans (not in a noisy few).
  for (std::size_t j = 0; j < scan.size(); ++j)
    distance_[j] = 2 * count_[j] > kLearnScans ? sum_[j] / count_[j] : -1.0;
}

const std::vector<RangeReading>& TeamSilhouette::without_team(const std::vector<RangeReading>& scan,
                                                              const Grasp& grasp, double turn) {
  out_ = scan;
  const bool sized = scan.size() == distance_.size();
  for (std::size_t j = 0; j < out_.size(); ++j) {
    RangeReading& r = out_[j];
    if (!r.hit) continue;
    if (sized && learnt())
      r.hit = !(distance_[j] >= 0.0 && r.distance >= distance_[j] - tolerance_);
    else
      r.hit = !within_footprint(r, grasp, turn, kReach);  // while learning: the first scans' rule
  }
  return out_;
}

}  // namespace carry::agents
