#include "sandbox/model/law_docs.h"

#include <sstream>
#include <stdexcept>
#include <utility>
#include <vector>

#include "agents/avoidance_law.h"
#include "agents/safety_filter.h"
#include "agents/control_law.h"
#include "sandbox/model/sensor_keys.h"

namespace carry::sandbox {

namespace {

std::string value_text(const std::vector<double>& v) {
  bool same = true;
  for (double x : v) same = same && x == v.front();
  if (same) return agents::value_text(v.front());
  std::string t = "[";
  for (std::size_t i = 0; i < v.size(); ++i) t += (i ? ", " : "") + agents::value_text(v[i]);
  return t + "]";
}

std::string rows(const std::string& prefix, const agents::ParamTable& table) {
  std::ostringstream s;
  s << "| key | default | range | unit | meaning |\n| --- | --- | --- | --- | --- |\n";
  for (const auto& p : table) {
    std::string range = p.kind == agents::ParamKind::Boolean ? "true, false"
                        : p.kind == agents::ParamKind::Integer ? "whole, " + p.range.describe()
                                                               : p.range.describe();
    if (p.size() > 1) range = "each " + range + ", one number or " + std::to_string(p.size());
    if (p.within_sensing) range += ", at most `sensing.range`";
    const std::string value = p.kind == agents::ParamKind::Boolean ? (p.value.front() != 0.0 ? "true" : "false")
                                                                   : value_text(p.value);
    s << "| `" << prefix << p.key << "` | " << value << " | " << range << " | " << p.unit << " | "
      << p.doc << (p.live ? "" : " (not live in the window)") << " |\n";
  }
  return s.str();
}

}  // namespace

std::string law_tables_markdown() {
  std::ostringstream out;
  // Control laws: those with the same table (the composite law and its ablations) share one.
  std::vector<std::pair<std::string, std::string>> groups;  // names, rows
  for (const auto& name : agents::control_law_names()) {
    const std::string r = rows("controller.", agents::control_law_table(name));
    bool joined = false;
    for (auto& [names, other] : groups)
      if (other == r) names += ", " + name, joined = true;
    if (!joined) groups.emplace_back(name, r);
  }
  for (const auto& [names, r] : groups)
    out << "Control law `controller.kind`: " << names << "\n\n" << r << "\n";
  for (const auto& name : agents::avoidance_law_names())
    out << "Avoidance law `avoidance.law: " << name << "`, its block `avoidance." << name << "`\n\n"
        << rows("avoidance." + name + ".", agents::avoidance_law_table(name)) << "\n";
  out << "Safety filter `avoidance.safety`, around any avoidance law\n\n"
      << rows("avoidance.safety.", agents::safety_filter_table()) << "\n";
  out << "Range ring, its keys at the top of `sensing:`\n\n" << rows("sensing.", range_ring_keys()) << "\n";
  for (const auto& name : sensor_block_names())
    out << "Sensor block `sensing." << name << "`\n\n" << rows("sensing." + name + ".", sensor_keys(name)) << "\n";
  return out.str();
}

std::string key_unit(const std::string& path) {
  const std::size_t dot = path.find('.'), second = path.find('.', dot + 1);
  if (dot == std::string::npos) return "";
  const std::string section = path.substr(0, dot);
  if (section == "controller") {  // the block is flat: the unit that every law declaring the key agrees on
    std::string unit;
    bool found = false;
    for (const auto& law : agents::control_law_names())
      if (const auto* p = agents::find_param(agents::control_law_table(law), path.substr(dot + 1))) {
        if (found && p->unit != unit) return "";
        unit = p->unit;
        found = true;
      }
    return unit;
  }
  if (section == "sensing" && second == std::string::npos) {  // the range scan's own keys, at the top of sensing:
    const auto* p = agents::find_param(range_ring_keys(), path.substr(dot + 1));
    return p ? p->unit : "";
  }
  if (second == std::string::npos) return "";
  const std::string block = path.substr(dot + 1, second - dot - 1), key = path.substr(second + 1);
  try {
    if (section == "avoidance" && block == "safety")
      if (const auto* p = agents::find_param(agents::safety_filter_table(), key)) return p->unit;
    if (section == "avoidance" && block != "safety")
      if (const auto* p = agents::find_param(agents::avoidance_law_table(block), key)) return p->unit;
    if (section == "sensing")
      if (const auto* p = agents::find_param(sensor_keys(block), key)) return p->unit;
  } catch (const std::invalid_argument&) {  // no such law or sensor
  }
  return "";
}

}  // namespace carry::sandbox
