#include "sandbox/app/live_values.h"

#include <algorithm>
#include <cmath>
#include <cstdlib>

#include "agents/avoidance_law.h"
#include "agents/control_law.h"
#include "sandbox/model/number_text.h"

namespace carry::sandbox {

namespace {

// One parameter of a law, where it lives in the scenario.
struct LawValue {
  std::string path;
  const agents::ParamSpec* spec;
  agents::Params* params;
};

std::vector<LawValue> law_values(Scenario& s) {
  std::vector<LawValue> out;
  for (const auto& spec : agents::control_law_table(s.controller.gains.law))
    if (spec.live) out.push_back({"controller." + spec.key, &spec, &s.controller.gains.params});
  const std::string& law = s.avoidance.law;
  auto& block = s.avoidance.laws[law];
  for (const auto& spec : agents::avoidance_law_table(law))
    if (spec.live) out.push_back({"avoidance." + law + "." + spec.key, &spec, &block});
  for (auto& v : out)
    if (!v.params->has(v.spec->key)) v.params->set(v.spec->key, v.spec->value);
  return out;
}

std::string last_part(const std::string& path) { return path.substr(path.rfind('.') + 1); }

}  // namespace

std::vector<LiveValue> live_values(const Scenario& scenario) {
  Scenario s = scenario;  // law_values fills in defaults
  std::vector<LiveValue> out = {{"task.v_des", "", "m/s", s.task.v_des},
                                {"floor.mu_f", "", "", s.floor.mu_f},
                                {"floor.mu_v", "", "N s/m", s.floor.mu_v}};
  for (const auto& v : law_values(s)) out.push_back({v.path, "", v.spec->unit, v.params->values(v.spec->key).front()});
  for (auto& lv : out) {
    const std::string key = last_part(lv.path);
    const bool unique = std::count_if(out.begin(), out.end(), [&](const LiveValue& o) { return last_part(o.path) == key; }) == 1;
    lv.name = unique ? key : lv.path;
  }
  return out;
}

std::string live_value_names(const Scenario& s) {
  std::string names;
  for (const auto& lv : live_values(s)) names += (names.empty() ? "" : ", ") + lv.name;
  return names;
}

std::string set_live_value(Scenario& s, const std::string& name, double v) {
  const auto values = live_values(s);
  const auto it = std::find_if(values.begin(), values.end(), [&](const LiveValue& lv) { return lv.name == name || lv.path == name; });
  if (it == values.end()) return "no live value '" + name + "' (" + live_value_names(s) + ")";
  if (!std::isfinite(v)) return name + " must be a finite number";
  if (it->path == "task.v_des" || it->path == "floor.mu_f" || it->path == "floor.mu_v") {
    const bool zero_ok = it->path != "task.v_des";
    if (v < 0.0 || (!zero_ok && v == 0.0)) return name + (zero_ok ? " must be >= 0" : " must be > 0");
    (it->path == "task.v_des" ? s.task.v_des : it->path == "floor.mu_f" ? s.floor.mu_f : s.floor.mu_v) = v;
    return "";
  }
  Scenario edited = s;
  for (const auto& lv : law_values(edited)) {
    if (lv.path != it->path) continue;
    const std::vector<double> entries(lv.spec->size(), v);
    if (const std::string why = agents::check_param(*lv.spec, entries); !why.empty()) return name + " " + why;
    lv.params->set(lv.spec->key, entries);
    if (lv.spec->within_sensing) edited.sensing.sensor.range = std::max(edited.sensing.sensor.range, v);
  }
  s = edited;
  return "";
}

std::string set_live_value(Scenario& s, const std::string& text) {
  const auto eq = text.find('=');
  if (eq == std::string::npos) return "not NAME=NUMBER: '" + text + "'";
  const std::string name = text.substr(0, eq), value = text.substr(eq + 1);
  char* end = nullptr;
  const double v = std::strtod(value.c_str(), &end);
  if (value.empty() || *end != '\0' || !std::isfinite(v)) return "not a finite number: '" + value + "'";
  return set_live_value(s, name, v);
}

}  // namespace carry::sandbox
