#pragma once
// The scenario file's name of each enum value, one table per enum (windup, corner,
// failure mode, speed profile, placement rule, attachment): the loader, the writer and the
// summary all read them here. Laws, sensors and shapes are named by their registries.

#include <stdexcept>
#include <string>
#include <utility>
#include <vector>

#include "agents/controller_config.h"
#include "sandbox/model/scenario.h"

namespace carry::sandbox {

template <class E>
using NameTable = std::vector<std::pair<E, std::string>>;

inline const NameTable<agents::Windup>& windup_names() {
  static const NameTable<agents::Windup> t = {{agents::Windup::None, "none"}, {agents::Windup::Freeze, "freeze"}};
  return t;
}
inline const NameTable<agents::CornerIntegral>& corner_names() {
  static const NameTable<agents::CornerIntegral> t = {{agents::CornerIntegral::Rotate, "rotate"},
                                                      {agents::CornerIntegral::Carry, "carry"},
                                                      {agents::CornerIntegral::Reset, "reset"}};
  return t;
}
inline const NameTable<FailureMode>& failure_mode_names() {
  static const NameTable<FailureMode> t = {
      {FailureMode::Stop, "stop"}, {FailureMode::Constant, "constant"}, {FailureMode::Detach, "detach"}};
  return t;
}
inline const NameTable<agents::SpeedProfile::Kind>& speed_profile_names() {
  using Kind = agents::SpeedProfile::Kind;
  static const NameTable<Kind> t = {{Kind::Constant, "constant"}, {Kind::Sine, "sine"}, {Kind::Piecewise, "piecewise"}};
  return t;
}
inline const NameTable<Placement>& placement_names() {  // Explicit (attach points) has no rule name
  static const NameTable<Placement> t = {{Placement::Even, "even"}, {Placement::Random, "random"}};
  return t;
}
inline const NameTable<Attachment>& attachment_names() {
  static const NameTable<Attachment> t = {{Attachment::Weld, "weld"}, {Attachment::Rigid, "rigid"}};
  return t;
}

template <class E>
const std::string& name_of(E value, const NameTable<E>& table) {
  for (const auto& [e, name] : table)
    if (e == value) return name;
  throw std::logic_error("name_of: a value without a name");
}

template <class E>
E value_of(const std::string& name, const NameTable<E>& table) {
  for (const auto& [e, n] : table)
    if (n == name) return e;
  throw std::invalid_argument("unknown name '" + name + "'");
}

template <class E>
std::vector<std::string> names(const NameTable<E>& table) {
  std::vector<std::string> out;
  for (const auto& entry : table) out.push_back(entry.second);
  return out;
}

}  // namespace carry::sandbox
