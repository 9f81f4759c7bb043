#pragma once
// A scenario as plain, validated structs: what scenario_loader produces from a
// YAML file and everything else consumes. Units are SI; angles in radians.
// Defaults are the paper's Section V setup (N = 6 placed evenly).

#include <Eigen/Core>
#include <cstdint>
#include <map>
#include <string>
#include <vector>

#include "agents/controller_config.h"
#include "obstacles/obstacle.h"
#include "obstacles/range_scan.h"
#include "planning/planning_problem.h"
#include "sandbox/model/bodies.h"
#include "sandbox/model/robot_hardware.h"

namespace carry::sandbox {

struct ControllerDef {
  agents::ControllerGains gains;
  double control_dt = 0.0;  ///< controller period [s]; 0 means every physics step
};

/// A goal region: the run records when the centre of mass first enters it.
struct GoalDef {
  bool enabled = false;
  Eigen::Vector2d position{0.0, 0.0};  ///< [m]
  double tolerance = 0.5;              ///< radius of the goal region [m], > 0
  bool stop = true;                    ///< end the run when it is reached
};

struct TaskDef {
  double v_des = 0.1;             ///< target speed [m/s], > 0; a sine profile's mean
  agents::SpeedProfile profile;   ///< v_des(t) (task.speed_profile); constant by default
  double heading = 0.5235987756;  ///< target direction gamma, CCW from world x [rad]
  GoalDef goal;
  /// The planned polyline of the centre of mass, start to goal, once planned
  /// (never read from a file); its segments are the robots' goal lines.
  std::vector<Eigen::Vector2d> route;
};

/// `planner:`: plan goal lines to task.goal through the course with OMPL.
struct PlannerDef {
  bool enabled = false;
  planning::PlannerConfig config;
  double clearance = 0.3;  ///< footprint margin [m], >= 0
  agents::CornerIntegral corner = agents::CornerIntegral::Rotate;  ///< the file's default too
};

/// Static obstacles, given explicitly or produced by the generators (resolved at load).
struct CourseDef {
  std::string source;  ///< the course file, or the scenario file for an inline course
  std::vector<obstacles::ObstacleDef> obstacles;
};

struct SensingDef {
  bool enabled = false;  ///< the range scan: on when `sensing:` has its keys (or none) or avoidance is on
  obstacles::RangeSensorDef sensor;
  /// The other sensors' blocks `sensing.<name>` (sensor_keys.h), each with every key.
  std::map<std::string, agents::Params> blocks;
  /// A sensor's block: as given, else its defaults.
  agents::Params block(const std::string& name) const;
};

struct SimulationDef {
  double dt = 0.002;        ///< physics step [s], in (0, 0.1]
  double duration = 300.0;  ///< simulated time [s], > 0
  std::uint64_t seed = 1;   ///< the one seed of every random choice
  Attachment attachment = Attachment::Weld;
  int velocity_iterations = 8;  ///< Box2D solver iterations, >= 1
  int position_iterations = 3;  ///< Box2D solver iterations, >= 0
  /// End the run once the team has been still (speed under kStallSpeedFraction of v_des(t))
  /// this long [s]: a stall that will not end, in a benchmark; 0: never, else >= kStallTime.
  double stop_on_stall = 0.0;
};

/// Under this fraction of v_des(t) the team counts as not moving (summary's stall).
inline constexpr double kStallSpeedFraction = 0.1;
/// Not moving this long at the end of a run is a stall [s] (summary.h).
inline constexpr double kStallTime = 10.0;

struct OutputsDef {
  std::string telemetry = "telemetry.csv";  ///< file name in the output folder, "" for none
  std::string summary = "summary.json";     ///< file name in the output folder, "" for none
  double telemetry_interval = 0.1;          ///< simulated seconds between rows [s]; 0: every step
};

/// The paper's team: six robots placed evenly on the default payload's perimeter,
/// as the loader places them when a file gives no robots.
RobotsDef default_robots();

struct Scenario {
  std::string source;                  ///< the file it came from
  std::string name;                    ///< its `name:`, else the file's stem
  std::string description;             ///< its `description:` (kept when saved)
  std::vector<std::string> overrides;  ///< the --set key=value applied, in order
  PayloadDef payload;
  RobotsDef robots = default_robots();
  TeamDef team;  ///< sensors, force caps, failures, per-robot gains (robots: block)
  FloorDef floor;
  ControllerDef controller;
  TaskDef task;
  CourseDef course;
  SensingDef sensing;
  agents::AvoidanceGains avoidance;
  PlannerDef planner;
  SimulationDef simulation;
  OutputsDef outputs;
};

/// m of eq. (2): payload and robots [kg].
inline double system_mass(const Scenario& s) { return system_mass(s.payload, s.robots); }
/// The system's centre of mass in the payload frame [m].
inline Eigen::Vector2d system_com_local(const Scenario& s) { return system_com_local(s.payload, s.robots); }

/// The agent configuration of robot `robot` (its own gains in a heterogeneous team);
/// robot < 0: the team's, from the controller block.
agents::AgentConfig agent_config(const Scenario& s, int robot = -1);
/// How far the chosen avoidance law needs the range sensor to reach: the largest of its
/// distances declared within_sensing (FIRAS's influence) [m]; 0 with avoidance off.
double avoidance_reach(const Scenario& s);
/// "" when sensing.range reaches avoidance_reach(s), else why not (for the loader and the window).
std::string sensing_reach_error(const Scenario& s);
/// Why the chosen avoidance law refuses its block's keys together (gap's defer without
/// heading_hold); "" when it takes them.
std::string avoidance_keys_error(const Scenario& s);
/// Why the chosen avoidance law cannot run: it reads the compass (AvoidanceLaw::uses_compass)
/// and sensing.heading is switched off; "" when it can.
std::string compass_error(const Scenario& s);
/// v_des(t) of the task [m/s].
inline double desired_speed(const Scenario& s, double t) { return s.task.profile.at(s.task.v_des, t); }
/// The speed that sets scales and bands when v_des varies [m/s].
inline double nominal_speed(const Scenario& s) { return s.task.profile.nominal(s.task.v_des); }

}  // namespace carry::sandbox
