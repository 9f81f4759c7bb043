#include "sandbox/simulation/sensor.h"

#include <iterator>
#include <stdexcept>
#include <utility>

#include "sandbox/model/sensor_keys.h"
#include "sandbox/simulation/sensors/builtin_sensors.h"

namespace carry::sandbox {

namespace {

using BuiltinFactory = std::unique_ptr<Sensor> (*)(const Scenario&, int);
const std::pair<const char*, BuiltinFactory> kBuiltins[] = {
    {"velocity", make_velocity_sensor}, {"heading", make_heading_sensor}, {"range_scan", make_range_scan}};
constexpr std::size_t kBuiltinCount = std::size(kBuiltins);

// By name, in the order of registration; the built-ins are entered on first use so that
// no static-initialization order or linker pruning can lose them.
std::vector<std::pair<std::string, SensorFactory>>& kinds() {
  static std::vector<std::pair<std::string, SensorFactory>> k(std::begin(kBuiltins), std::end(kBuiltins));
  return k;
}

}  // namespace

void register_sensor(const std::string& name, SensorFactory factory) {
  if (name.empty() || !factory) throw std::invalid_argument("registering a sensor needs a name and a factory");
  for (auto& [n, f] : kinds())
    if (n == name) {
      f = std::move(factory);
      return;
    }
  kinds().emplace_back(name, std::move(factory));
}

SensorFactory unregister_sensor(const std::string& name) {
  auto& k = kinds();
  for (std::size_t i = kBuiltinCount; i < k.size(); ++i)  // the built-ins come first
    if (k[i].first == name) {
      SensorFactory f = std::move(k[i].second);
      k.erase(k.begin() + static_cast<std::ptrdiff_t>(i));
      return f;
    }
  throw std::invalid_argument("no sensor '" + name + "' that can be unregistered (the built-ins cannot)");
}

std::vector<std::unique_ptr<Sensor>> make_sensors(const Scenario& scenario, int robot) {
  std::vector<std::unique_ptr<Sensor>> out;
  for (const auto& [name, make] : kinds()) {
    auto s = make(scenario, robot);
    if (!s) throw std::logic_error("the sensor factory '" + name + "' made nothing");
    out.push_back(std::move(s));
  }
  return out;
}

std::vector<std::string> sensor_names() {
  std::vector<std::string> n;
  for (const auto& [name, f] : kinds()) n.push_back(name);
  return n;
}

bool only_builtin_sensors() {
  const auto& k = kinds();
  if (k.size() != kBuiltinCount) return false;
  for (std::size_t i = 0; i < kBuiltinCount; ++i) {
    const BuiltinFactory* f = k[i].second.target<BuiltinFactory>();
    if (!f || *f != kBuiltins[i].second) return false;  // replaced by register_sensor()
  }
  return true;
}

SensorRegistrar::SensorRegistrar(const std::string& name, agents::ParamTable keys, SensorFactory factory) {
  if (!keys.empty()) register_sensor_keys(name, std::move(keys));
  register_sensor(name, std::move(factory));
}

}  // namespace carry::sandbox
