#include "obstacles/shape.h"

#include <map>
#include <stdexcept>

#include "obstacles/builtin_shapes.h"  // generated: one NAME_shape() per file of obstacles/shapes/

namespace carry::obstacles {

namespace {

const std::map<std::string, ShapeTraits>& table() {
  static const std::map<std::string, ShapeTraits> t = [] {
    std::map<std::string, ShapeTraits> m;
    for (auto& traits : builtin_shapes()) m.emplace(traits.name, std::move(traits));
    return m;
  }();
  return t;
}

}  // namespace

const ShapeTraits& shape_traits(const std::string& name) {
  const auto it = table().find(name);
  if (it == table().end()) throw std::invalid_argument("unknown obstacle shape '" + name + "'");
  return it->second;
}

std::vector<std::string> shape_names() {
  std::vector<std::string> n;
  for (const auto& [name, t] : table()) n.push_back(name);
  return n;
}

}  // namespace carry::obstacles
