#pragma once
// One sensor of one robot: what it reads of the world into that robot's Measurement at a
// control tick, from its own body and its own stream of the seed, never the payload's state
// or a teammate's. The robot's readings are the sum of its sensors (sensors/): the velocity
// sensor, the heading (compass) and the range scan. Adding one is one file: a class derived
// from Sensor and a registration,
//
//   static const carry::sandbox::SensorRegistrar my_sensor("my_sensor", my_keys(),
//       [](const Scenario& s, int robot) -> std::unique_ptr<Sensor> { ... });
//
// whose keys are the block `sensing.my_sensor: {...}` of a scenario file (sensor_keys.h).

#include <functional>
#include <memory>
#include <string>
#include <vector>

#include "agents/measurement.h"
#include "agents/parameters.h"
#include "obstacles/range_sensor.h"
#include "sandbox/model/scenario.h"
#include "sandbox/simulation/world.h"

namespace carry::sandbox {

class Sensor {
 public:
  virtual ~Sensor() = default;
  /// Writes this sensor's fields of robot `robot`'s Measurement m at a control tick.
  virtual void read(const World& world, int robot, agents::Measurement& m) = 0;
  /// The rays of the last scan, for the window and the videos; null for a sensor without.
  virtual const std::vector<obstacles::RangeRay>* rays() const { return nullptr; }
  /// Whether `edited` (the window's change of `current`) needs this sensor made anew.
  virtual bool changes_with(const Scenario& current, const Scenario& edited) const = 0;
};

/// Robot `robot`'s sensor of one kind for a scenario. A sensor switched off is made too, and
/// writes "no reading" (no heading, no rays), so that every robot has one of each kind.
using SensorFactory = std::function<std::unique_ptr<Sensor>(const Scenario& scenario, int robot)>;

/// Registers (or replaces) a kind of sensor; with a table its block `sensing.<name>` is read.
void register_sensor(const std::string& name, SensorFactory factory);
/// Removes a kind registered with register_sensor() and returns its factory (to register it
/// again); its keys stay. std::invalid_argument for a built-in or an unknown kind.
SensorFactory unregister_sensor(const std::string& name);
/// Robot `robot`'s sensors, one per kind in the order of registration (the built-ins first:
/// velocity, heading, range_scan).
std::vector<std::unique_ptr<Sensor>> make_sensors(const Scenario& scenario, int robot);
/// Every kind of sensor by name, built-ins first.
std::vector<std::string> sensor_names();
/// Whether the registry holds the three built-in kinds and no other (none replaced).
bool only_builtin_sensors();

struct SensorRegistrar {
  SensorRegistrar(const std::string& name, agents::ParamTable keys, SensorFactory factory);
};

}  // namespace carry::sandbox
