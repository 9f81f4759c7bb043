#include "sandbox/model/param_blocks.h"

#include <algorithm>
#include <cmath>
#include <string>

#include "agents/avoidance_law.h"
#include "agents/control_law.h"
#include "agents/safety_filter.h"
#include "sandbox/model/names.h"

namespace carry::sandbox {

namespace {

std::string takes(const char* what, const std::string& name, const agents::ParamTable& table) {
  return "the " + std::string(what) + " '" + name + "' takes " + agents::param_keys(table);
}

}  // namespace

agents::Params read_params(Section& sec, const agents::ParamTable& table, const agents::Params& base) {
  agents::Params p;
  for (const auto& spec : table) {
    const std::vector<double> fallback = base.has(spec.key) && base.values(spec.key).size() == spec.size()
                                             ? base.values(spec.key)
                                             : spec.value;
    switch (spec.kind) {
      case agents::ParamKind::Number:
        p.set(spec.key, sec.numbers(spec.key, fallback, spec.range));
        break;
      case agents::ParamKind::Integer: {
        const auto bound = [](double x) { return static_cast<int>(std::clamp(x, -2e9, 2e9)); };
        p.set(spec.key, sec.integer(spec.key, bound(fallback.front()), bound(std::ceil(spec.range.lo)),
                                    bound(std::floor(spec.range.hi))));
        break;
      }
      case agents::ParamKind::Boolean:
        p.set(spec.key, sec.boolean(spec.key, fallback.front() != 0.0) ? 1.0 : 0.0);
        break;
    }
  }
  return p;
}

void write_params(YAML::Emitter& e, const agents::ParamTable& table, const agents::Params& p) {
  for (const auto& spec : table) {
    const auto& v = p.has(spec.key) ? p.values(spec.key) : spec.value;
    e << YAML::Key << spec.key << YAML::Value;
    if (spec.kind == agents::ParamKind::Boolean) {
      e << (v.front() != 0.0);
    } else if (spec.kind == agents::ParamKind::Integer) {
      e << static_cast<long long>(v.front());
    } else if (v.size() == 1) {
      e << v.front();
    } else {
      e << YAML::Flow << YAML::BeginSeq;
      for (double x : v) e << x;
      e << YAML::EndSeq;
    }
  }
}

void read_control_law(Section& sec, agents::ControllerGains& g) {
  g.law = sec.choice("kind", g.law, agents::control_law_names());  // the registered laws
  g.params = read_params(sec, agents::control_law_table(g.law), g.params);
}

std::string control_law_context(const agents::ControllerGains& g) {
  return takes("control law", g.law, agents::control_law_table(g.law)) + " (besides kind, control_dt)";
}

void read_avoidance(Section sec, agents::AvoidanceGains& a) {
  a.enabled = sec.boolean("enabled", sec.yaml().IsDefined() && !sec.yaml().IsNull());
  a.law = sec.choice("law", a.law, agents::avoidance_law_names());  // the registered laws
  a.windup = value_of(sec.choice("windup", name_of(a.windup, windup_names()), names(windup_names())), windup_names());
  a.grasp_error = sec.number("grasp_error", a.grasp_error, Range{0.0, 0.5, false, false});
  {
    const bool given = sec.has("safety");
    Section block = sec.section("safety");
    if (given && !block.yaml().IsMap() && !block.yaml().IsNull()) sec.fail("safety", "expected a map: enabled, margin, rate");
    a.safety = read_params(block, agents::safety_filter_table(), a.safety);
    block.finish("the safety filter avoidance.safety takes " + agents::param_keys(agents::safety_filter_table()));
    if (const std::string why = agents::safety_conflict(a.safety); !why.empty()) sec.fail("safety", why);
  }
  for (const auto& name : agents::avoidance_law_names()) {
    const auto& table = agents::avoidance_law_table(name);
    const bool given = sec.has(name);
    Section block = sec.section(name);
    if (!given && name != a.law) continue;
    if (given && !block.yaml().IsMap() && !block.yaml().IsNull()) sec.fail(name, "expected a map of the law's parameters");
    a.laws[name] = read_params(block, table, a.laws.count(name) ? a.laws.at(name) : agents::Params());
    block.finish(takes("avoidance law", name, table));
  }
  // A law's key outside its block: a file of the flat layout, or a slip. Say where it goes.
  if (sec.yaml().IsMap())
    for (auto it = sec.yaml().begin(); it != sec.yaml().end(); ++it) {
      const std::string key = it->first.Scalar();
      std::string owners;
      for (const auto& name : agents::avoidance_law_names())
        if (agents::find_param(agents::avoidance_law_table(name), key)) owners += (owners.empty() ? "" : ", ") + name;
      if (owners.empty()) continue;
      const std::string law = agents::find_param(agents::avoidance_law_table(a.law), key) ? a.law : owners.substr(0, owners.find(','));
      sec.fail(key, "a parameter of the avoidance law " + owners + ": give it in the law's block, avoidance." + law + "." +
                        key + " (e.g. avoidance: {law: " + law + ", " + law + ": {" + key + ": ...}})");
    }
  sec.finish();
}

void write_control_law(YAML::Emitter& e, const agents::ControllerGains& g) {
  e << YAML::Key << "kind" << YAML::Value << g.law;
  write_params(e, agents::control_law_table(g.law), g.params);
}

void write_avoidance(YAML::Emitter& e, const agents::AvoidanceGains& a) {
  e << YAML::Key << "enabled" << YAML::Value << a.enabled << YAML::Key << "law" << YAML::Value << a.law;
  e << YAML::Key << "windup" << YAML::Value << name_of(a.windup, windup_names());
  e << YAML::Key << "grasp_error" << YAML::Value << a.grasp_error;
  e << YAML::Key << "safety" << YAML::Value << YAML::Flow << YAML::BeginMap;
  write_params(e, agents::safety_filter_table(), a.safety);
  e << YAML::EndMap;
  auto blocks = a.laws;
  blocks[a.law];  // the chosen law's block, every key explicit, even when none was given
  for (const auto& [name, params] : blocks) {
    e << YAML::Key << name << YAML::Value << YAML::Flow << YAML::BeginMap;
    write_params(e, agents::avoidance_law_table(name), params);
    e << YAML::EndMap;
  }
}

}  // namespace carry::sandbox
