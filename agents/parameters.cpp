#include "agents/parameters.h"

#include <algorithm>
#include <cmath>
#include <sstream>
#include <stdexcept>

namespace carry::agents {

std::string value_text(double x) {
  std::ostringstream s;
  s << x;
  return s.str();
}

bool ParamRange::contains(double x) const {
  if (!std::isfinite(x)) return false;
  if (lo_open ? !(x > lo) : !(x >= lo)) return false;
  if (hi_open ? !(x < hi) : !(x <= hi)) return false;
  return true;
}

std::string ParamRange::describe() const {
  const bool has_lo = std::isfinite(lo), has_hi = std::isfinite(hi);
  if (has_lo && has_hi)
    return std::string("in ") + (lo_open ? "(" : "[") + value_text(lo) + ", " + value_text(hi) + (hi_open ? ")" : "]");
  if (has_lo) return std::string(lo_open ? "> " : ">= ") + value_text(lo);
  if (has_hi) return std::string(hi_open ? "< " : "<= ") + value_text(hi);
  return "finite";
}

const ParamSpec* find_param(const ParamTable& table, const std::string& key) {
  for (const auto& p : table)
    if (p.key == key) return &p;
  return nullptr;
}

std::string param_keys(const ParamTable& table) {
  std::string keys;
  for (const auto& p : table) keys += (keys.empty() ? "" : ", ") + p.key;
  return keys.empty() ? "none" : keys;
}

Params::Params(const ParamTable& table) {
  for (const auto& p : table) entries_.emplace_back(p.key, p.value);
}

bool Params::has(const std::string& key) const {
  return std::any_of(entries_.begin(), entries_.end(), [&](const auto& e) { return e.first == key; });
}

const std::vector<double>& Params::values(const std::string& key) const {
  for (const auto& e : entries_)
    if (e.first == key) return e.second;
  throw std::invalid_argument("no parameter '" + key + "'");
}

double Params::number(const std::string& key) const {
  const auto& v = values(key);
  if (v.size() != 1) throw std::invalid_argument("parameter '" + key + "' has " + std::to_string(v.size()) + " entries, not 1");
  return v.front();
}

Eigen::Vector4d Params::vec4(const std::string& key) const {
  const auto& v = values(key);
  if (v.size() != 4) throw std::invalid_argument("parameter '" + key + "' has " + std::to_string(v.size()) + " entries, not 4");
  return {v[0], v[1], v[2], v[3]};
}

void Params::set(const std::string& key, std::vector<double> v) {
  for (auto& e : entries_)
    if (e.first == key) {
      e.second = std::move(v);
      return;
    }
  entries_.emplace_back(key, std::move(v));
}

std::string check_param(const ParamSpec& spec, const std::vector<double>& v) {
  if (v.size() != spec.size()) return "needs " + std::to_string(spec.size()) + (spec.size() == 1 ? " entry" : " entries");
  for (double x : v) {
    if (spec.kind == ParamKind::Boolean && x != 0.0 && x != 1.0) return "must be true or false";
    if (spec.kind == ParamKind::Integer && std::isfinite(x) && x != std::round(x)) return "must be a whole number";
    if (!spec.range.contains(x)) return (spec.size() == 1 ? "must be " : "entries must be ") + spec.range.describe();
  }
  return "";
}

void check_params(const ParamTable& table, const Params& params, const std::string& who) {
  for (const auto& [key, v] : params.entries())
    if (!find_param(table, key))
      throw std::invalid_argument(who + ": no parameter '" + key + "' (it takes " + param_keys(table) + ")");
  for (const auto& spec : table) {
    if (!params.has(spec.key)) throw std::invalid_argument(who + ": " + spec.key + " is missing");
    const auto& v = params.values(spec.key);
    const std::string why = check_param(spec, v);
    if (why.empty()) continue;
    std::ostringstream msg;
    msg << who << ": " << spec.key << " " << why << ", got";
    for (double x : v) msg << " " << x;
    throw std::invalid_argument(msg.str());
  }
}

double sensing_reach(const ParamTable& table, const Params& params) {
  double reach = 0.0;
  for (const auto& spec : table)
    if (spec.within_sensing && params.has(spec.key))
      for (double x : params.values(spec.key)) reach = std::max(reach, x);
  return reach;
}

}  // namespace carry::agents
