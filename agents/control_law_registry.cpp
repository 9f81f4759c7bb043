// The registries of control and avoidance laws, by name, each with the table of its
// parameters. The built-in laws are entered when a registry is first used, so that no
// static-initialization order or linker pruning of static libraries can lose them.

#include <map>
#include <stdexcept>

#include "agents/avoidance_law.h"
#include "agents/composite_law.h"
#include "agents/control_law.h"
#include "agents/escape_law.h"
#include "agents/gap_law.h"
#include "agents/map_law.h"
#include "agents/repulsive_term.h"
#include "agents/vortex_law.h"

namespace carry::agents {

namespace {

// One registry of laws of one kind: by name, a factory and the parameters it takes.
template <class Factory>
class Registry {
 public:
  struct Entry {
    ParamTable table;
    Factory make;
  };

  Registry(const char* what, std::map<std::string, Entry> builtins) : what_(what), table_(std::move(builtins)) {}

  void add(const std::string& name, ParamTable table, Factory f) {
    if (name.empty() || !f) throw std::invalid_argument(std::string("registering a ") + what_ + " needs a name and a factory");
    for (std::size_t i = 0; i < table.size(); ++i) {
      const auto& spec = table[i];
      if (spec.key.empty() || spec.value.empty())
        throw std::invalid_argument(std::string(what_) + " " + name + ": a parameter needs a key and a default");
      if (!check_param(spec, spec.value).empty())
        throw std::invalid_argument(std::string(what_) + " " + name + ": the default of " + spec.key + " " +
                                    check_param(spec, spec.value));
      for (std::size_t j = 0; j < i; ++j)
        if (table[j].key == spec.key)
          throw std::invalid_argument(std::string(what_) + " " + name + ": parameter " + spec.key + " declared twice");
    }
    table_[name] = {std::move(table), std::move(f)};
  }
  const Entry& at(const std::string& name) const {
    const auto it = table_.find(name);
    if (it == table_.end()) {
      std::string known;
      for (const auto& [n, e] : table_) known += (known.empty() ? "" : ", ") + n;
      throw std::invalid_argument(std::string("unknown ") + what_ + " '" + name + "' (known: " + known + ")");
    }
    return it->second;
  }
  // `given` over the law's defaults, checked.
  Params complete(const std::string& name, const Params& given) const {
    const ParamTable& table = at(name).table;
    Params p(table);
    for (const auto& [key, v] : given.entries()) p.set(key, v);
    check_params(table, p, std::string(what_) + " " + name);
    return p;
  }
  std::vector<std::string> names() const {
    std::vector<std::string> n;
    for (const auto& [name, e] : table_) n.push_back(name);
    return n;  // a std::map is sorted
  }

 private:
  const char* what_;
  std::map<std::string, Entry> table_;
};

using ControlLaws = Registry<ControlLawFactory>;
using AvoidanceLaws = Registry<AvoidanceLawFactory>;

ControlLaws& control_laws() {
  static ControlLaws r("control law", [] {
    std::map<std::string, ControlLaws::Entry> t;
    for (auto& [name, factory] : composite_laws()) t[name] = {composite_law_table(), factory};
    return t;
  }());
  return r;
}

AvoidanceLaws& avoidance_laws() {
  static AvoidanceLaws r(
      "avoidance law",
      {{"firas", {FirasLaw::table(), [](const Params& p) { return std::make_unique<FirasLaw>(p); }}},
       {"vortex", {VortexLaw::table(), [](const Params& p) { return std::make_unique<VortexLaw>(p); }}},
       {"gap", {GapLaw::table(), [](const Params& p) { return std::make_unique<GapLaw>(p); }}},
       {"escape", {EscapeLaw::table(), [](const Params& p) { return std::make_unique<EscapeLaw>(p); }}},
       {"map", {MapLaw::table(), [](const Params& p) { return std::make_unique<MapLaw>(p); }}}});
  return r;
}

}  // namespace

void register_control_law(const std::string& name, ParamTable table, ControlLawFactory f) {
  control_laws().add(name, std::move(table), std::move(f));
}
const ParamTable& control_law_table(const std::string& name) { return control_laws().at(name).table; }
Params control_law_params(const ControllerGains& g) { return control_laws().complete(g.law, g.params); }
std::unique_ptr<ControlLaw> make_control_law(const ControllerGains& g) {
  return control_laws().at(g.law).make(control_law_params(g));
}
std::vector<std::string> control_law_names() { return control_laws().names(); }

void register_avoidance_law(const std::string& name, ParamTable table, AvoidanceLawFactory f) {
  avoidance_laws().add(name, std::move(table), std::move(f));
}
const ParamTable& avoidance_law_table(const std::string& name) { return avoidance_laws().at(name).table; }
Params avoidance_law_params(const AvoidanceGains& g) {
  static const Params none;
  const auto it = g.laws.find(g.law);
  return avoidance_laws().complete(g.law, it == g.laws.end() ? none : it->second);
}
std::unique_ptr<AvoidanceLaw> make_avoidance_law(const AvoidanceGains& g) {
  return avoidance_laws().at(g.law).make(avoidance_law_params(g));
}
std::vector<std::string> avoidance_law_names() { return avoidance_laws().names(); }

}  // namespace carry::agents
