// The registries of control and avoidance laws, by name. The built-in laws are
// entered when a registry is first used, so that no static-initialization order
// or linker pruning of static libraries can lose them.

#include <map>
#include <stdexcept>

#include "agents/avoidance_law.h"
#include "agents/composite_law.h"
#include "agents/control_law.h"
#include "agents/gap_law.h"
#include "agents/repulsive_term.h"
#include "agents/vortex_law.h"

namespace carry::agents {

namespace {

// One registry of factories by name, for laws of one kind.
template <class Factory>
class Registry {
 public:
  Registry(const char* what, std::map<std::string, Factory> builtins) : what_(what), table_(std::move(builtins)) {}

  void add(const std::string& name, Factory f) {
    if (name.empty() || !f) throw std::invalid_argument(std::string("registering a ") + what_ + " needs a name and a factory");
    table_[name] = std::move(f);
  }
  template <class Gains>
  auto make(const Gains& gains) const {
    const auto it = table_.find(gains.law);
    if (it == table_.end()) {
      std::string known;
      for (const auto& [n, f] : table_) known += (known.empty() ? "" : ", ") + n;
      throw std::invalid_argument(std::string("unknown ") + what_ + " '" + gains.law + "' (known: " + known + ")");
    }
    return it->second(gains);
  }
  std::vector<std::string> names() const {
    std::vector<std::string> n;
    for (const auto& [name, f] : table_) n.push_back(name);
    return n;  // a std::map is sorted
  }

 private:
  const char* what_;
  std::map<std::string, Factory> table_;
};

Registry<ControlLawFactory>& control_laws() {
  static Registry<ControlLawFactory> r("control law", [] {
    std::map<std::string, ControlLawFactory> t;
    for (auto& [name, factory] : composite_laws()) t[name] = factory;
    return t;
  }());
  return r;
}

Registry<AvoidanceLawFactory>& avoidance_laws() {
  static Registry<AvoidanceLawFactory> r(
      "avoidance law", {{"firas", [](const AvoidanceGains& g) { return std::make_unique<FirasLaw>(g); }},
                        {"vortex", [](const AvoidanceGains& g) { return std::make_unique<VortexLaw>(g); }},
                        {"gap", [](const AvoidanceGains& g) { return std::make_unique<GapLaw>(g); }}});
  return r;
}

}  // namespace

void register_control_law(const std::string& name, ControlLawFactory f) { control_laws().add(name, std::move(f)); }
std::unique_ptr<ControlLaw> make_control_law(const ControllerGains& gains) { return control_laws().make(gains); }
std::vector<std::string> control_law_names() { return control_laws().names(); }

void register_avoidance_law(const std::string& name, AvoidanceLawFactory f) { avoidance_laws().add(name, std::move(f)); }
std::unique_ptr<AvoidanceLaw> make_avoidance_law(const AvoidanceGains& gains) { return avoidance_laws().make(gains); }
std::vector<std::string> avoidance_law_names() { return avoidance_laws().names(); }

}  // namespace carry::agents
