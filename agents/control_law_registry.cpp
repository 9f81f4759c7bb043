// The registries of control and avoidance laws, by name. The built-in laws are
// entered when a registry is first used, so that no static-initialization order
// or linker pruning of static libraries can lose them.

#include <algorithm>
#include <map>
#include <stdexcept>

#include "agents/avoidance_law.h"
#include "agents/composite_law.h"
#include "agents/control_law.h"
#include "agents/repulsive_term.h"

namespace carry::agents {

namespace {

template <class Factory>
std::string unknown(const char* what, const std::string& name, const std::map<std::string, Factory>& table) {
  std::string known;
  for (const auto& [n, f] : table) known += (known.empty() ? "" : ", ") + n;
  return std::string("unknown ") + what + " '" + name + "' (known: " + known + ")";
}

std::map<std::string, ControlLawFactory>& control_laws() {
  static std::map<std::string, ControlLawFactory> table = [] {
    std::map<std::string, ControlLawFactory> t;
    for (auto& [name, factory] : composite_laws()) t[name] = factory;
    return t;
  }();
  return table;
}

std::map<std::string, AvoidanceLawFactory>& avoidance_laws() {
  static std::map<std::string, AvoidanceLawFactory> table = [] {
    std::map<std::string, AvoidanceLawFactory> t;
    t["firas"] = [](const AvoidanceGains& g) { return std::make_unique<FirasLaw>(g); };
    return t;
  }();
  return table;
}

template <class Factory>
std::vector<std::string> names(const std::map<std::string, Factory>& table) {
  std::vector<std::string> n;
  for (const auto& [name, f] : table) n.push_back(name);
  return n;  // a std::map is sorted
}

}  // namespace

void register_control_law(const std::string& name, ControlLawFactory factory) {
  if (name.empty() || !factory) throw std::invalid_argument("register_control_law: a name and a factory are needed");
  control_laws()[name] = std::move(factory);
}

std::unique_ptr<ControlLaw> make_control_law(const ControllerGains& gains) {
  const auto& table = control_laws();
  const auto it = table.find(gains.law);
  if (it == table.end()) throw std::invalid_argument(unknown("control law", gains.law, table));
  return it->second(gains);
}

std::vector<std::string> control_law_names() { return names(control_laws()); }

void register_avoidance_law(const std::string& name, AvoidanceLawFactory factory) {
  if (name.empty() || !factory) throw std::invalid_argument("register_avoidance_law: a name and a factory are needed");
  avoidance_laws()[name] = std::move(factory);
}

std::unique_ptr<AvoidanceLaw> make_avoidance_law(const AvoidanceGains& gains) {
  const auto& table = avoidance_laws();
  const auto it = table.find(gains.law);
  if (it == table.end()) throw std::invalid_argument(unknown("avoidance law", gains.law, table));
  return it->second(gains);
}

std::vector<std::string> avoidance_law_names() { return names(avoidance_laws()); }

}  // namespace carry::agents
