#include "sandbox/app/live_values.h"

#include <cmath>
#include <cstdio>
#include <cstdlib>

namespace carry::sandbox {

namespace {

std::string number(double v) {
  char buf[32];
  std::snprintf(buf, sizeof buf, "%.3g", v);
  return buf;
}

// Where each live value lives in a scenario, by name.
double* field(Scenario& s, const std::string& name) {
  auto& g = s.controller.gains;
  if (name == "k") return &g.k;
  if (name == "k_i") return &g.k_i;
  if (name == "v_des") return &s.task.v_des;
  if (name == "mu_f") return &s.floor.mu_f;
  if (name == "mu_v") return &s.floor.mu_v;
  if (name == "gain") return &s.avoidance.gain;
  if (name == "influence") return &s.avoidance.influence;
  return nullptr;  // gamma: four entries
}

}  // namespace

const std::vector<LiveValue>& live_values() {
  static const std::vector<LiveValue> values = {
      {"k", "k", 0.01, 1.0, false, [](const Scenario& s) { return s.controller.gains.k; }},
      {"k_i", "k_I", 0.0, 0.1, true, [](const Scenario& s) { return s.controller.gains.k_i; }},
      {"gamma", "Gamma", 0.03, 3.0, false, [](const Scenario& s) { return s.controller.gains.gamma(1); }},
      {"v_des", "v_des", 0.01, 0.5, false, [](const Scenario& s) { return s.task.v_des; }},
      {"mu_f", "mu_f", 0.0, 0.5, true, [](const Scenario& s) { return s.floor.mu_f; }},
      {"mu_v", "mu_v", 0.0, 1.0, true, [](const Scenario& s) { return s.floor.mu_v; }},
      {"gain", "rep. gain", 0.01, 5.0, false, [](const Scenario& s) { return s.avoidance.gain; }},
      {"influence", "rep. range", 0.1, 3.1, false, [](const Scenario& s) { return s.avoidance.influence; }},
  };
  return values;
}

const std::vector<std::string>& live_value_names() {
  static const std::vector<std::string> names = [] {
    std::vector<std::string> n;
    for (const auto& v : live_values()) n.emplace_back(v.name);
    return n;
  }();
  return names;
}

std::string set_live_value(Scenario& s, const std::string& name, double v) {
  for (const auto& lv : live_values()) {
    if (name != lv.name) continue;
    if (!std::isfinite(v) || v < 0.0 || (!lv.zero_ok && v == 0.0)) return name + (lv.zero_ok ? " must be >= 0" : " must be > 0");
    if (name == "gamma") s.controller.gains.gamma.setConstant(v);
    else *field(s, name) = v;
    if (name == "influence" && s.sensing.sensor.range < v) s.sensing.sensor.range = v;
    return "";
  }
  return "no live value '" + name + "' (k, k_i, gamma, v_des, mu_f, mu_v, gain, influence)";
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

std::vector<std::string> live_values_text(const Scenario& s) {
  const auto& g = s.controller.gains;
  return {"values (the run's); e types one exactly:",
          "k = " + number(g.k) + " N s/m,  k_I = " + number(g.k_i) + " N/m",
          "Gamma = " + number(g.gamma(1)) + " I,  v_des = " + number(s.task.v_des) + " m/s",
          "mu_f = " + number(s.floor.mu_f) + ",  mu_v = " + number(s.floor.mu_v) + " N s/m",
          "rep. gain " + number(s.avoidance.gain) + " N m^2, range " + number(s.avoidance.influence) + " m"};
}

}  // namespace carry::sandbox
