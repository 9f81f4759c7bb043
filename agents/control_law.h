#pragma once
// A control law: what one robot computes from its own Measurement, in the spirit of
// Drake's controllers. It receives the robot's own readings and the velocity the task
// asks of it now, keeps its own state, and returns its force u_i. It never sees the
// payload, the team or the floor (agents/ includes Eigen only).
//
// Laws are registered by name with the table of parameters they take (parameters.h);
// `controller.kind` in a scenario file looks the name up and the controller block's other
// keys are the law's. Adding a law is one file: a class derived from ControlLaw and a
// registration,
//
//   static const carry::agents::ControlLawRegistrar my_law("my_law", my_table(),
//       [](const carry::agents::Params& p) { return std::make_unique<MyLaw>(p); });
//
// in a source file linked into the program (or register_control_law() before the
// scenario is loaded). The built-in laws are "composite", "teb", "peb" and "pi"
// (composite_law.h). A factory and set_params() receive every declared key, checked
// against the table.

#include <Eigen/Core>
#include <functional>
#include <memory>
#include <string>
#include <vector>

#include "agents/controller_config.h"
#include "agents/measurement.h"

namespace carry::agents {

class ControlLaw {
 public:
  virtual ~ControlLaw() = default;
  /// A copy with the same state (agents are copied when a team is built).
  virtual std::unique_ptr<ControlLaw> clone() const = 0;

  /// One control tick: integrates the law's state over m.dt (the first tick only
  /// starts it) and returns u_i [N], without the avoidance term. `target` is v_des d
  /// of the goal line followed now [m/s]; with `hold` the integrators keep their
  /// values over the interval just past (avoidance.windup: freeze).
  virtual Eigen::Vector2d act(const Measurement& m, const Eigen::Vector2d& target, bool hold) = 0;

  /// The robot has turned onto the next goal line: `turn` takes the old heading onto
  /// the new one, `target` is the new v_des d (zero past the last line).
  virtual void corner(CornerIntegral /*rule*/, const Eigen::Matrix2d& /*turn*/, const Eigen::Vector2d& /*target*/) {}

  /// New parameter values (the window's sliders), every declared key, checked; the state
  /// carries on.
  virtual void set_params(const Params& params) = 0;

  /// What the law exposes for telemetry, the summary and the tests; zeros where it
  /// has no such thing. Theta_i^ = [m_i^ kg, a_ifx^ N, a_ify^ N, a_iv^ N s/m].
  virtual Eigen::Vector4d estimates() const { return Eigen::Vector4d::Zero(); }
  /// int_0^t s_i dt [m].
  virtual Eigen::Vector2d error_integral() const { return Eigen::Vector2d::Zero(); }
  /// dTheta_i^/dt at the last tick.
  virtual Eigen::Vector4d estimate_rate() const { return Eigen::Vector4d::Zero(); }
  /// The prediction error e_i of eq. (20) at the last tick [W].
  virtual double prediction_error() const { return 0.0; }
};

using ControlLawFactory = std::function<std::unique_ptr<ControlLaw>(const Params&)>;

/// Registers (or replaces) a law under `name`, with the parameters it takes.
void register_control_law(const std::string& name, ParamTable table, ControlLawFactory factory);
/// The parameters the law `name` takes. Throws std::invalid_argument for an unknown name
/// (listing the known ones).
const ParamTable& control_law_table(const std::string& name);
/// gains.params completed with the law's defaults and checked against its table. Throws
/// std::invalid_argument "control law NAME: ..." for an unknown key or a bad value.
Params control_law_params(const ControllerGains& gains);
/// The law registered under gains.law, made with control_law_params(gains).
std::unique_ptr<ControlLaw> make_control_law(const ControllerGains& gains);
/// Every registered name, sorted.
std::vector<std::string> control_law_names();

/// Registers a law when a static object of this type is constructed.
struct ControlLawRegistrar {
  ControlLawRegistrar(const std::string& name, ParamTable table, ControlLawFactory factory) {
    register_control_law(name, std::move(table), std::move(factory));
  }
};

}  // namespace carry::agents
