#include "sandbox/experiments/sweep_axes.h"

#include <filesystem>
#include <limits>
#include <random>

namespace carry::sandbox::sweep_axes {

std::string yaml_text(const YAML::Node& n) {
  YAML::Emitter e;
  e << YAML::Flow << n;
  return e.c_str();
}

// grid: {key: [v1, v2], ...} -> the cartesian product, last key fastest.
Group grid(Section& top, const std::string& name) {
  Group g;
  const YAML::Node n = top.node(name);
  if (!n.IsMap() || n.size() == 0) top.fail(name, "expected a map of key paths to non-empty lists of values");
  std::vector<std::vector<std::string>> values;
  for (const auto& kv : n) {
    const std::string key = kv.first.as<std::string>();
    if (!kv.second.IsSequence() || kv.second.size() == 0)
      top.fail_at(kv.second, name + "." + key, "expected a non-empty list of values");
    g.keys.push_back(key);
    g.at.push_back(kv.second);
    values.emplace_back();
    for (const auto& v : kv.second) values.back().push_back(yaml_text(v));
  }
  std::vector<std::size_t> index(values.size(), 0);
  for (;;) {
    std::vector<std::string> row;
    for (std::size_t k = 0; k < values.size(); ++k) row.push_back(values[k][index[k]]);
    g.rows.push_back(row);
    if (g.rows.size() > static_cast<std::size_t>(kMaxPoints)) top.fail(name, "more than a million points");
    if (!next_index(index, [&](std::size_t k) { return values[k].size(); })) break;
  }
  return g;
}

// zip: {key: [...], ...} with lists of one length -> value i of every key together.
Group zip(Section& top) {
  Group g;
  const YAML::Node n = top.node("zip");
  if (!n.IsMap() || n.size() == 0) top.fail("zip", "expected a map of key paths to lists of one length");
  std::size_t length = 0;
  for (const auto& kv : n) {
    const std::string key = kv.first.as<std::string>();
    if (!kv.second.IsSequence() || kv.second.size() == 0)
      top.fail_at(kv.second, "zip." + key, "expected a non-empty list of values");
    if (length && kv.second.size() != length)
      top.fail_at(kv.second, "zip." + key, "has " + std::to_string(kv.second.size()) + " values, the other lists " +
                                               std::to_string(length));
    length = kv.second.size();
    g.keys.push_back(key);
    g.at.push_back(kv.second);
  }
  for (std::size_t i = 0; i < length; ++i) {
    std::vector<std::string> row;
    for (const auto& kv : n) row.push_back(yaml_text(kv.second[i]));
    g.rows.push_back(row);
  }
  return g;
}

// random: {samples: N, seed: S, ranges: {key: [lo, hi]}} -> N uniform samples.
Group random_group(Section& top) {
  Section r = top.section("random");
  Group g;
  const int samples = r.integer("samples", 10, 1, kMaxPoints);
  std::mt19937_64 rng(r.unsigned_integer("seed", 1));
  const YAML::Node ranges = r.node("ranges");
  if (!ranges.IsMap() || ranges.size() == 0) r.fail("ranges", "expected a map of key paths to [low, high]");
  std::vector<std::pair<double, double>> bounds;
  for (const auto& kv : ranges) {
    const std::string key = kv.first.as<std::string>();
    double lo = 0, hi = 0;
    try {
      if (!kv.second.IsSequence() || kv.second.size() != 2) throw YAML::Exception(YAML::Mark(), "");
      lo = kv.second[0].as<double>();
      hi = kv.second[1].as<double>();
    } catch (const YAML::Exception&) {
      r.fail_at(kv.second, "random.ranges." + key, "expected [low, high], two numbers");
    }
    if (!(lo < hi)) r.fail_at(kv.second, "random.ranges." + key, "low must be below high");
    g.keys.push_back(key);
    g.at.push_back(kv.second);
    bounds.emplace_back(lo, hi);
  }
  r.finish();
  for (int i = 0; i < samples; ++i) {
    std::vector<std::string> row;
    for (const auto& [lo, hi] : bounds) {
      const double u = static_cast<double>(rng() >> 11) * 0x1.0p-53;  // the same on every platform
      char buf[32];
      std::snprintf(buf, sizeof buf, "%.17g", lo + u * (hi - lo));
      row.push_back(buf);
    }
    g.rows.push_back(row);
  }
  return g;
}

// variants: {axis: {label: {key: value, ..., base: FILE}}}: each axis a set of named
// variants, the product of the axes in file order, the last fastest.
Group variants(Section& top, const std::string& folder) {
  Group g;
  g.named = true;
  const YAML::Node n = top.node("variants");
  if (!n.IsMap() || n.size() == 0)
    top.fail("variants", "expected a map of axis names to maps of labels to overrides");
  struct Variant {
    std::string label, base;
    std::vector<std::string> set;
    YAML::Node at;
  };
  std::vector<std::vector<Variant>> axes;
  for (const auto& axis : n) {
    const std::string name = axis.first.as<std::string>();
    if (!axis.second.IsMap() || axis.second.size() == 0)
      top.fail_at(axis.second, "variants." + name, "expected a map of labels to overrides ({key: value, ...})");
    g.keys.push_back(name);
    g.at.push_back(axis.second);
    axes.emplace_back();
    for (const auto& v : axis.second) {
      Variant var;
      var.label = v.first.as<std::string>();
      var.at = v.second;
      const std::string where = "variants." + name + "." + var.label;
      if (!v.second.IsMap()) top.fail_at(v.second, where, "expected a map of key paths to values (and base: FILE)");
      for (const auto& kv : v.second) {
        const std::string key = kv.first.as<std::string>();
        if (key == "base") {
          var.base = (std::filesystem::path(folder) / kv.second.as<std::string>()).lexically_normal().string();
          if (!std::filesystem::is_regular_file(var.base))
            top.fail_at(kv.second, where + ".base", "no scenario file at " + var.base);
        } else {
          var.set.push_back(key + "=" + yaml_text(kv.second));
        }
      }
      axes.back().push_back(var);
    }
  }
  std::vector<std::size_t> index(axes.size(), 0);
  for (;;) {
    std::vector<std::string> row, set;
    std::vector<YAML::Node> origins;
    std::string base;
    for (std::size_t k = 0; k < axes.size(); ++k) {
      const Variant& v = axes[k][index[k]];
      row.push_back(v.label);
      set.insert(set.end(), v.set.begin(), v.set.end());
      origins.push_back(v.at);
      if (!v.base.empty()) {
        if (!base.empty())
          top.fail_at(v.at, "variants." + g.keys[k] + "." + v.label,
                      "names a base, and so does another variant of the same point");
        base = v.base;
      }
    }
    g.rows.push_back(row);
    g.sets.push_back(set);
    g.bases.push_back(base);
    g.origins.push_back(origins);
    if (g.rows.size() > static_cast<std::size_t>(kMaxPoints)) top.fail("variants", "more than a million points");
    if (!next_index(index, [&](std::size_t k) { return axes[k].size(); })) break;
  }
  return g;
}

Group seeds(Section& top) {
  Group g;
  g.keys = {"simulation.seed"};
  const YAML::Node n = top.node("seeds");
  g.at = {n};
  if (n.IsScalar()) {
    const int count = top.integer("seeds", 1, 1, kMaxPoints);
    for (int s = 1; s <= count; ++s) g.rows.push_back({std::to_string(s)});
  } else if (n.IsSequence() && n.size() > 0) {
    for (const auto& v : n) {
      try {
        g.rows.push_back({std::to_string(v.as<std::uint64_t>())});
      } catch (const YAML::Exception&) {
        top.fail_at(v, "seeds", "expected whole numbers >= 0");
      }
    }
  } else if (n.IsMap()) {  // {from: F, count: N}: seeds F .. F+N-1, e.g. held out from tuning
    Section r = top.section("seeds");
    const std::uint64_t from = r.unsigned_integer("from", 1);
    const int count = r.integer("count", 1, 1, kMaxPoints);
    r.finish();
    if (from > std::numeric_limits<std::uint64_t>::max() - static_cast<std::uint64_t>(count))
      top.fail("seeds", "from + count overflows a 64-bit seed");
    for (int s = 0; s < count; ++s) g.rows.push_back({std::to_string(from + static_cast<std::uint64_t>(s))});
  } else {
    top.fail("seeds", "expected a count, a non-empty list of seeds or {from: F, count: N}");
  }
  return g;
}

}  // namespace carry::sandbox::sweep_axes
