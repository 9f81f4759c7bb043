#pragma once
// Input checks for the agents' hot paths: inline and allocation-free, the message is
// built only on failure.

#include <Eigen/Core>
#include <cmath>
#include <sstream>
#include <stdexcept>

namespace carry::agents::detail {

[[noreturn, gnu::cold, gnu::noinline]] inline void fail(const char* who, const char* what, double value) {
  std::ostringstream msg;
  msg << who << ": " << what << ", got " << value;
  throw std::invalid_argument(msg.str());
}

/// Throws std::invalid_argument "who: what, got value" unless ok.
inline void require(bool ok, const char* who, const char* what, double value) {
  if (__builtin_expect(!ok, 0)) fail(who, what, value);
}

/// TransportAgent's checks of a tick's own readings and step, which AgentBatch makes too:
/// an error reads the same from either.
inline void check_readings(const Eigen::Vector2d& v, const Eigen::Vector2d& last_force) {
  require(std::isfinite(v.x()) && std::isfinite(v.y()), "TransportAgent", "measured velocity must be finite, x", v.x());
  require(std::isfinite(last_force.x()) && std::isfinite(last_force.y()), "TransportAgent",
          "last force must be finite, x", last_force.x());
}
inline void check_step(double dt) {
  require(std::isfinite(dt) && dt > 0.0, "TransportAgent", "dt must be finite and > 0", dt);
}

}  // namespace carry::agents::detail
