#pragma once
// Which of a robot's own range readings are its own team. With occlusion (sensing.occlusion)
// the payload and the teammates stop the rays, a centimetre from the robot on one side; a
// robot that took them for obstacles would push off its own payload. The ring is mounted on
// the robot, which is welded to the payload, so each ray meets the team at the same distance
// all run long: the robot learns that distance per ray from its first scans (their mean, to
// be nearly free of the range noise) and then drops every hit at it or beyond, keeping any
// that ends nearer (an obstacle between the robot and its team).
//
// Which rays meet the team is told, in the first scans only, from the grasp the robot
// assumes: a hit within its footprint grown by kReach (a grasp known to a few per cent is
// enough); without a grasp every hit of the first scans is the team. Assumed: nothing but
// the team lies that close at the start, and the ring keeps its pose on the robot (a change
// of the ring's size starts the learning again).

#include <vector>

#include "agents/controller_config.h"
#include "agents/measurement.h"

namespace carry::agents {

class TeamSilhouette {
 public:
  static constexpr int kLearnScans = 20;  // scans averaged per ray
  static constexpr double kReach = 0.3;   // [m] beyond the assumed footprint, still the team at the start

  /// `tolerance` [m]: how much nearer than the learnt distance a hit may end and still be the
  /// team (the range noise of one scan and the welds' give).
  explicit TeamSilhouette(double tolerance = 0.03) : tolerance_(tolerance) {}

  /// Learns from a new scan while learning; nothing otherwise.
  /// `turn` [rad]: the payload's turn since the start, by the robot's compass.
  void learn(const std::vector<RangeReading>& scan, const Grasp& grasp, double turn);
  /// The readings with the team's hits turned to misses (a copy, kept until the next call).
  const std::vector<RangeReading>& without_team(const std::vector<RangeReading>& scan, const Grasp& grasp,
                                                double turn);
  void set_tolerance(double tolerance) { tolerance_ = tolerance; }
  bool learnt() const { return scans_ >= kLearnScans; }
  /// The learnt distance at which ray j meets the team [m]; negative for a ray that does not.
  double team_distance(std::size_t j) const { return j < distance_.size() ? distance_[j] : -1.0; }
  /// Every ray's team_distance(), by ray.
  const std::vector<double>& team_distances() const { return distance_; }

 private:
  void restart(std::size_t rays);

  double tolerance_;
  int scans_ = 0;
  std::vector<double> sum_;       // per ray, of the team's distances seen while learning [m]
  std::vector<int> count_;        // per ray, scans in which it met the team
  std::vector<double> distance_;  // per ray, learnt; < 0: not the team
  std::vector<RangeReading> out_;
};

}  // namespace carry::agents
