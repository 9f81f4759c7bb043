#pragma once
// When a run's state can no longer be trusted.

#include "sandbox/simulation/world.h"

namespace carry::sandbox {

/// A welded robot this far from its attachment point [m] means Box2D's solver has
/// failed (too few velocity iterations for the number of welds): the run stops.
/// Healthy runs flex by microns, 1e-5 m even through obstacle contacts.
constexpr double kWeldFailure = 0.01;

/// Why a run's state can no longer be trusted, checked after every step (carry run
/// stops, the window pauses): Diverged, a non-finite centre-of-mass velocity or payload
/// angle; WeldsFailed, a welded robot more than kWeldFailure from its attachment point
/// after a step (World::max_attachment_error).
enum class Breakdown { None, Diverged, WeldsFailed };
Breakdown breakdown(const World& w);

}  // namespace carry::sandbox
