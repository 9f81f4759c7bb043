#pragma once
// A local avoidance law: what a robot adds to its control law from its own range
// readings (the paper's proposed extension, its Fig. 9). A law may add a force
// (FIRAS, vortex), steer the velocity its control law tracks (gap), and say when
// the integrators should be held (avoidance.windup: freeze). Registered by name with the
// table of its parameters, like the control laws (control_law.h); `avoidance.law` in a
// scenario looks it up and the block `avoidance.<law>` gives its parameters.
//
// Input is the robot's own: readings, velocity, odometry and the task. Never the
// payload's state, the teammates' or anything communicated.

#include <Eigen/Core>
#include <functional>
#include <memory>
#include <string>
#include <vector>

#include "agents/controller_config.h"
#include "agents/measurement.h"

namespace carry::agents {

/// What one robot knows at a control tick, for its avoidance law.
struct AvoidanceInput {
  /// Own range readings (never null in act()); empty at a tick where the law said it does
  /// not read them (AvoidanceLaw::reads_scan).
  const std::vector<RangeReading>* readings = nullptr;
  /// The readings were scanned at this tick; false while a scanner holds its last scan (sensing.rate).
  bool new_scan = true;
  Eigen::Vector2d velocity = Eigen::Vector2d::Zero();         ///< own measured velocity [m/s]
  Eigen::Vector2d target_velocity = Eigen::Vector2d::Zero();  ///< the task's v_des d [m/s]
  /// Own signed distance to the left of the current goal line, from own odometry [m].
  /// Under translation every robot of a team has the same value.
  double line_offset = 0.0;
  double t = 0.0;  ///< own clock [s]
  /// Own turn since the start, from own compass [rad], in (-pi, pi]; every robot welded to
  /// the payload reads the same. has_rotation false: no compass (or not asked for).
  double rotation = 0.0;
  bool has_rotation = false;
  const Grasp* grasp = nullptr;  ///< where the robot holds the payload (never null in act(); may be unknown)
  /// The robot's own ring sees its team (how it is mounted; sensing.occlusion): the payload
  /// hides what lies behind it. Defaults to true; the agent sets it from its configuration.
  bool team_in_view = true;
};

/// What the law does at this tick.
struct AvoidanceCommand {
  Eigen::Vector2d target_velocity = Eigen::Vector2d::Zero();  ///< the velocity the control law tracks
  Eigen::Vector2d force = Eigen::Vector2d::Zero();            ///< added to the control law's force [N]
  bool near = false;  ///< an obstacle near: with windup freeze the integrators are held
  int mode = 0;       ///< the law's mode, 0 = nothing sensed that matters; named by mode_name()
  /// The integrators and adaptive estimates held at this tick whatever avoidance.windup says
  /// (gap's defer: a robot that follows the team does not learn from following it).
  bool hold = false;
};

class AvoidanceLaw {
 public:
  virtual ~AvoidanceLaw() = default;
  virtual std::unique_ptr<AvoidanceLaw> clone() const = 0;
  virtual AvoidanceCommand act(const AvoidanceInput& in) = 0;
  /// New parameter values (the window's sliders), every declared key, checked; the law's
  /// state (a chosen side) carries on.
  virtual void set_params(const Params& params) = 0;
  /// The name of a mode returned by act() ("free" for 0), for the window and the videos.
  virtual const char* mode_name(int mode) const { return mode == 0 ? "free" : "avoid"; }
  /// Whether the law reads the robot's own compass: AvoidanceInput::rotation and the goal-line
  /// offset of the payload's centre rather than of the robot (gap with heading_hold > 0).
  virtual bool uses_compass() const { return false; }
  /// Whether act() reads AvoidanceInput::readings at this tick: a law that decides once per
  /// scan says no between scans, and the robot spares the work of filtering them.
  virtual bool reads_scan(bool new_scan) const {
    (void)new_scan;
    return true;
  }
};

using AvoidanceLawFactory = std::function<std::unique_ptr<AvoidanceLaw>(const Params&)>;

/// Registers (or replaces) a law under `name`, with the parameters it takes.
void register_avoidance_law(const std::string& name, ParamTable table, AvoidanceLawFactory factory);
/// The parameters the law `name` takes. Throws std::invalid_argument for an unknown name.
const ParamTable& avoidance_law_table(const std::string& name);
/// The chosen law's block, gains.laws[gains.law], completed with its defaults and checked.
/// Throws std::invalid_argument "avoidance law NAME: ..." for an unknown key or a bad value.
Params avoidance_law_params(const AvoidanceGains& gains);
/// The law registered under gains.law, made with avoidance_law_params(gains).
std::unique_ptr<AvoidanceLaw> make_avoidance_law(const AvoidanceGains& gains);
std::vector<std::string> avoidance_law_names();

struct AvoidanceLawRegistrar {
  AvoidanceLawRegistrar(const std::string& name, ParamTable table, AvoidanceLawFactory factory) {
    register_avoidance_law(name, std::move(table), std::move(factory));
  }
};

}  // namespace carry::agents
