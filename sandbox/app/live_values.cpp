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

struct Target {
  const char* name;
  double* value;
  bool zero_ok;  // >= 0 rather than > 0
};

}  // namespace

const std::vector<std::string>& live_value_names() {
  static const std::vector<std::string> names = {"k", "k_i", "gamma", "v_des", "mu_f", "mu_v", "gain", "influence"};
  return names;
}

std::string set_live_value(Scenario& s, const std::string& text) {
  const auto eq = text.find('=');
  if (eq == std::string::npos) return "not NAME=NUMBER: '" + text + "'";
  const std::string name = text.substr(0, eq), value = text.substr(eq + 1);
  char* end = nullptr;
  const double v = std::strtod(value.c_str(), &end);
  if (value.empty() || *end != '\0' || !std::isfinite(v)) return "not a finite number: '" + value + "'";
  auto& g = s.controller.gains;
  double gamma = g.gamma(1);
  const Target targets[] = {{"k", &g.k, false},         {"k_i", &g.k_i, true},       {"gamma", &gamma, false},
                            {"v_des", &s.task.v_des, false}, {"mu_f", &s.floor.mu_f, true}, {"mu_v", &s.floor.mu_v, true},
                            {"gain", &s.avoidance.gain, false}, {"influence", &s.avoidance.influence, false}};
  for (const auto& t : targets) {
    if (name != t.name) continue;
    if (v < 0.0 || (!t.zero_ok && v == 0.0)) return name + (t.zero_ok ? " must be >= 0" : " must be > 0");
    *t.value = v;
    if (name == "gamma") g.gamma.setConstant(v);
    if (name == "influence" && s.sensing.sensor.range < v) s.sensing.sensor.range = v;
    return "";
  }
  return "no live value '" + name + "' (k, k_i, gamma, v_des, mu_f, mu_v, gain, influence)";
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
