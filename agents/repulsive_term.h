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

/// The FIRAS potential's parameters (the keys gain, influence and max_force of firas and vortex).
struct FirasGains {
  double gain = 0.02;      ///< eta [N m^2], > 0
  double influence = 0.8;  ///< rho_0, no force from points farther than this [m], > 0
  double max_force = 0.0;  ///< cap on |u_rep| [N]; 0 for none

  /// The FIRAS keys, for the tables of the laws built on it.
  static ParamTable table();
  /// From the keys gain, influence and max_force of `p`.
  static FirasGains from(const Params& p);
};

/// The FIRAS term as the avoidance law "firas".
class FirasLaw : public AvoidanceLaw {
 public:
  static const ParamTable& table();
  /// `params` holds every key of table(), checked (the registry's).
  explicit FirasLaw(const Params& params) : gains_(FirasGains::from(params)) {}
  std::unique_ptr<AvoidanceLaw> clone() const override { return std::make_unique<FirasLaw>(*this); }
  /// The task's target velocity, the FIRAS force, near = a point within rho_0.
  AvoidanceCommand act(const AvoidanceInput& in) override;
  void set_params(const Params& params) override { gains_ = FirasGains::from(params); }
  const char* mode_name(int mode) const override { return mode == 0 ? "free" : "repel"; }

 private:
  FirasGains gains_;
};

/// eta (1/rho - 1/rho_0) / rho^2 of one point at `distance` within rho_0 (rho >= 1 mm) [N].
double firas_magnitude(double distance, const FirasGains& g);

/// u_rep [N] from the readings; zero when nothing is within rho_0.
Eigen::Vector2d repulsive_force(const std::vector<RangeReading>& readings, const FirasGains& g);

/// Whether any reading lies within the influence distance.
bool obstacle_within_influence(const std::vector<RangeReading>& readings, const FirasGains& g);

}  // namespace carry::agents
