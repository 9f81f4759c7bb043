#pragma once
// What the engine accepts. Box2D works in float and asserts (aborting the process) on
// values that are valid in double: polygons below its minimum area, masses or
// inertias that overflow float, non-finite or huge positions and angles. The loader
// checks every value that reaches Box2D against these limits, and the counts of steps,
// telemetry rows and video frames before a run starts, so bad values end in a
// message naming the key, never in an abort or an overflow.

#include "sandbox/model/yaml_reader.h"

namespace carry::sandbox::limits {

inline Range between(double lo, double hi) { return {lo, hi, false, false}; }

inline const Range kLength = between(0.01, 1000.0);     ///< payload sides [m]
inline const Range kRadius = between(0.001, 10.0);      ///< robot radius [m]
inline const Range kMass = between(1e-4, 1e6);          ///< payload and robot masses [kg]
inline const Range kInertia = between(1e-6, 1e9);       ///< payload inertia [kg m^2]
inline const Range kPosition = between(-1e5, 1e5);      ///< the world's extent [m] (float ulp 8 mm there)
inline const Range kAngle = between(-1e4, 1e4);         ///< [rad]
inline const Range kSpeed = between(-100.0, 100.0);     ///< initial velocities [m/s], [rad/s]
inline const Range kStep = {1e-6, 0.1, false, false};   ///< simulation.dt [s]
constexpr double kMaxSteps = 1e9;                       ///< duration / dt
constexpr double kMaxFrames = 1e6;                      ///< frames of one video

}  // namespace carry::sandbox::limits
