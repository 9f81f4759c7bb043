#pragma once
// A local avoidance law: the force a robot adds to its control law from its own
// range readings (the paper's proposed extension, its Fig. 9), and whether an
// obstacle is near enough to hold the integrators (avoidance.windup: freeze).
// Registered by name like the control laws (control_law.h); `avoidance.law` in a
// scenario looks it up. The built-in law is "firas" (repulsive_term.h).

#include <Eigen/Core>
#include <functional>
#include <memory>
#include <string>
#include <vector>

#include "agents/controller_config.h"
#include "agents/measurement.h"

namespace carry::agents {

class AvoidanceLaw {
 public:
  virtual ~AvoidanceLaw() = default;
  virtual std::unique_ptr<AvoidanceLaw> clone() const = 0;
  /// The avoidance force from the robot's own readings at a tick [N].
  virtual Eigen::Vector2d force(const std::vector<RangeReading>& readings) = 0;
  /// Whether an obstacle is near (the windup rule holds the integrators then).
  virtual bool near(const std::vector<RangeReading>& readings) const = 0;
};

using AvoidanceLawFactory = std::function<std::unique_ptr<AvoidanceLaw>(const AvoidanceGains&)>;

void register_avoidance_law(const std::string& name, AvoidanceLawFactory factory);
/// The law registered under gains.law. Throws std::invalid_argument for an unknown name.
std::unique_ptr<AvoidanceLaw> make_avoidance_law(const AvoidanceGains& gains);
std::vector<std::string> avoidance_law_names();

struct AvoidanceLawRegistrar {
  AvoidanceLawRegistrar(const std::string& name, AvoidanceLawFactory factory) {
    register_avoidance_law(name, std::move(factory));
  }
};

}  // namespace carry::agents
