#pragma once
// The local repulsive obstacle term: Khatib's FIRAS potential
//   U(rho) = eta/2 (1/rho - 1/rho_0)^2 for rho <= rho_0, else 0,
// whose force on the robot from a sensed point at distance rho in direction n is
//   F = eta (1/rho - 1/rho_0) / rho^2 (-n),
// averaged over the sensor's R rays (so a wall seen by many rays does not weigh
// more than the ring resolves), optionally capped. It uses only the robot's own
// range readings: no payload state, no teammates.

#include <Eigen/Core>
#include <vector>

#include "agents/avoidance_law.h"
#include "agents/controller_config.h"
#include "agents/measurement.h"

namespace carry::agents {

/// The FIRAS term as the avoidance law "firas".
class FirasLaw : public AvoidanceLaw {
 public:
  /// Throws std::invalid_argument for a gain or influence that is not finite and > 0.
  explicit FirasLaw(const AvoidanceGains& gains);
  std::unique_ptr<AvoidanceLaw> clone() const override { return std::make_unique<FirasLaw>(*this); }
  /// The task's target velocity, the FIRAS force, near = a point within rho_0.
  AvoidanceCommand act(const AvoidanceInput& in) override;
  const char* mode_name(int mode) const override { return mode == 0 ? "free" : "repel"; }

 private:
  AvoidanceGains gains_;
};

/// eta (1/rho - 1/rho_0) / rho^2 of one point at `distance` within rho_0 (rho >= 1 mm) [N].
double firas_magnitude(double distance, const AvoidanceGains& g);

/// u_rep [N] from the readings; zero when avoidance is off or nothing is within rho_0.
Eigen::Vector2d repulsive_force(const std::vector<RangeReading>& readings, const AvoidanceGains& g);

/// Whether any reading lies within the influence distance.
bool obstacle_within_influence(const std::vector<RangeReading>& readings, const AvoidanceGains& g);

/// Throws std::invalid_argument "avoidance law <law>: ..." unless gain and influence are
/// finite and > 0 and max_force is finite and >= 0 (the FIRAS part of firas and vortex).
void check_firas_gains(const AvoidanceGains& g);

}  // namespace carry::agents
