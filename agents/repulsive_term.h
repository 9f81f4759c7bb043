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

#include "agents/controller_config.h"
#include "agents/measurement.h"

namespace carry::agents {

/// u_rep [N] from the readings; zero when avoidance is off or nothing is within rho_0.
Eigen::Vector2d repulsive_force(const std::vector<RangeReading>& readings, const AvoidanceGains& g);

/// Whether any reading lies within the influence distance.
bool obstacle_within_influence(const std::vector<RangeReading>& readings, const AvoidanceGains& g);

}  // namespace carry::agents
