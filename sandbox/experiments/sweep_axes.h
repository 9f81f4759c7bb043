#pragma once
// The axis groups of a sweep file, each expanded into rows of values: grid (a cartesian
// product), zip (parallel lists), random (uniform samples), variants (named sets of
// overrides, each maybe with its own base) and seeds. Private to the experiments layer;
// load_sweep (sweep.cpp) multiplies the groups into points.

#include <yaml-cpp/yaml.h>

#include <string>
#include <vector>

#include "sandbox/model/yaml_reader.h"

namespace carry::sandbox::sweep_axes {

inline constexpr int kMaxPoints = 1000000;

// One axis group: its keys and, per value index, one YAML value per key. A group of
// named variants has, per row, each axis's label and the overrides (and base) they stand for.
struct Group {
  std::vector<std::string> keys;
  std::vector<YAML::Node> at;                     // where each key stands, for messages
  std::vector<std::vector<std::string>> rows;     // rows[i][k]: value i of key k
  bool named = false;                             // variants: the rows are labels
  std::vector<std::vector<std::string>> sets;     // per row: "key=value" of its variants
  std::vector<std::string> bases;                 // per row: the base a variant names, or ""
  std::vector<std::vector<YAML::Node>> origins;   // per row: each variant's entry, for messages
};

/// Advances a mixed-radix counter, its last digit fastest, digit k counting to size(k);
/// false once it has wrapped round to all zeros (every combination seen).
template <class Size>
bool next_index(std::vector<std::size_t>& index, const Size& size) {
  std::size_t k = index.size();
  while (k > 0 && ++index[k - 1] == size(k - 1)) index[--k] = 0;
  return k > 0;
}

/// A YAML value in flow style, as an override's value ("key=" + yaml_text(v)).
std::string yaml_text(const YAML::Node& n);

/// grid: {key: [v1, v2], ...} under `name` of `top`: the cartesian product, last key fastest.
Group grid(Section& top, const std::string& name);
/// zip: {key: [...], ...}, lists of one length: value i of every key together.
Group zip(Section& top);
/// random: {samples: N, seed: S, ranges: {key: [lo, hi]}}: N uniform samples.
Group random_group(Section& top);
/// variants: {axis: {label: {key: value, ..., base: FILE}}}, bases relative to `folder`.
Group variants(Section& top, const std::string& folder);
/// seeds: a count, a list, or {from: F, count: N}: simulation.seed.
Group seeds(Section& top);

}  // namespace carry::sandbox::sweep_axes
