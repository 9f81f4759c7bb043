#include "sandbox/experiments/sweep.h"

#include <algorithm>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <limits>
#include <random>
#include <sstream>

#include "sandbox/model/input_error.h"
#include "sandbox/model/scenario_loader.h"
#include "sandbox/model/scenario_writer.h"
#include "sandbox/model/yaml_reader.h"
#include "sandbox/recording/summary_json.h"

namespace carry::sandbox {

namespace {

constexpr int kMaxPoints = 1000000;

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

std::string yaml_text(const YAML::Node& n) {
  YAML::Emitter e;
  e << YAML::Flow << n;
  return e.c_str();
}

void flatten(const Json& j, const std::string& prefix, std::vector<std::string>& out) {
  for (const auto& [k, v] : j.items()) {
    const std::string key = prefix.empty() ? k : prefix + "." + k;
    if (v.is_object())
      flatten(v, key, out);
    else if (!v.is_array() && !v.is_string())
      out.push_back(key);
  }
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
    std::size_t k = values.size();
    while (k > 0 && ++index[k - 1] == values[k - 1].size()) index[--k] = 0;
    if (k == 0) break;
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
    std::size_t k = axes.size();
    while (k > 0 && ++index[k - 1] == axes[k - 1].size()) index[--k] = 0;
    if (k == 0) break;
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

Condition condition(Section& top, const YAML::Node& n, const std::vector<std::string>& fields,
                    const std::string& where = "success") {
  Condition c;
  c.text = n.IsScalar() ? n.as<std::string>() : "";
  std::istringstream in(c.text);
  static const std::vector<std::string> ops = {"==", "!=", "<", "<=", ">", ">="};
  if (!(in >> c.field >> c.op >> c.value) || !in.eof() || std::find(ops.begin(), ops.end(), c.op) == ops.end())
    top.fail_at(n, where, "expected 'field op value', e.g. 'obstacles.contacts == 0', got '" + c.text + "'");
  if (std::find(fields.begin(), fields.end(), c.field) == fields.end())
    top.fail_at(n, where, "unknown summary field '" + c.field + "'");
  return c;
}

// A list of summary fields at `key` of `sec` (`where` in messages, located in the sweep file).
std::vector<std::string> field_list(Section& top, Section& sec, const std::string& key, const std::string& where,
                                    const std::vector<std::string>& fields) {
  const YAML::Node n = sec.node(key);
  if (!n.IsSequence() || n.size() == 0) sec.fail(key, "expected a non-empty list of summary fields");
  std::vector<std::string> out;
  for (const auto& m : n) {
    const std::string f = m.IsScalar() ? m.as<std::string>() : "";
    if (std::find(fields.begin(), fields.end(), f) == fields.end())
      top.fail_at(m, where, "unknown summary field '" + f + "'");
    out.push_back(f);
  }
  return out;
}

}  // namespace

std::string text_hash(const std::string& text) {
  std::uint64_t h = 1469598103934665603ULL;
  for (unsigned char c : text) h = (h ^ c) * 1099511628211ULL;
  char buf[17];
  std::snprintf(buf, sizeof buf, "%016llx", static_cast<unsigned long long>(h));
  return buf;
}

std::vector<std::string> summary_fields() {
  Summary s;
  s.route = Summary::Route{};
  s.goal = Summary::Goal{};
  std::vector<std::string> out;
  flatten(to_json(s), "", out);
  return out;
}

Sweep load_sweep(const std::string& path) {
  const std::string text = read_input_file(path, "sweep file");
  auto origin = std::make_shared<Origin>();
  origin->file = path;
  const YAML::Node root = load_yaml(text, path);
  if (!root.IsMap()) origin->fail(root, "", "expected a map: base, grid, zip, random, seeds, metrics, success");
  Section top(origin, root, "");

  Sweep sweep;
  SweepDef& d = sweep.def;
  d.file = path;
  const std::string folder = std::filesystem::path(path).parent_path().string();
  const std::string base = top.text("base", "");
  if (!base.empty()) {
    d.base = (std::filesystem::path(folder) / base).lexically_normal().string();
    if (!std::filesystem::is_regular_file(d.base)) top.fail("base", "no scenario file at " + d.base);
  }
  std::vector<YAML::Node> set_at;
  if (top.has("set")) {
    const YAML::Node n = top.node("set");
    if (!n.IsMap()) top.fail("set", "expected a map of key paths to values");
    for (const auto& kv : n) {
      d.set.push_back(kv.first.as<std::string>() + "=" + yaml_text(kv.second));
      set_at.push_back(kv.second);
    }
  }
  std::vector<Group> groups;
  if (top.has("variants")) groups.push_back(variants(top, folder));
  if (top.has("grid")) groups.push_back(grid(top, "grid"));
  if (top.has("zip")) groups.push_back(zip(top));
  if (top.has("random")) groups.push_back(random_group(top));
  if (top.has("seeds")) groups.push_back(seeds(top));
  const std::vector<std::string> fields = summary_fields();
  if (top.has("metrics")) d.metrics = field_list(top, top, "metrics", "metrics", fields);
  if (top.has("success")) {
    const YAML::Node n = top.node("success");
    if (n.IsScalar()) {
      d.success.push_back(condition(top, n, fields));
    } else if (n.IsSequence() && n.size() > 0) {
      for (const auto& c : n) d.success.push_back(condition(top, c, fields));
    } else {
      top.fail("success", "expected a condition or a list of them");
    }
  }
  if (top.has("table")) {
    Section t = top.section("table");
    d.table.present = true;
    if (t.has("counts")) {
      const YAML::Node n = t.node("counts");
      if (!n.IsMap() || n.size() == 0) t.fail("counts", "expected a map of column names to conditions");
      for (const auto& kv : n)
        d.table.counts.emplace_back(kv.first.as<std::string>(),
                                    condition(top, kv.second, fields, "table.counts." + kv.first.as<std::string>()));
    }
    if (t.has("medians")) d.table.medians = field_list(top, t, "medians", "table.medians", fields);
    t.finish();
  }
  Section out = top.section("outputs");
  d.telemetry = out.boolean("telemetry", false);
  d.video = out.boolean("video", false);
  d.figures = out.boolean("figures", false);
  out.finish();
  top.finish();
  if (d.base.empty() && !(groups.size() && groups.front().named &&
                          std::all_of(groups.front().bases.begin(), groups.front().bases.end(),
                                      [](const std::string& b) { return !b.empty(); })))
    top.fail_here("needs 'base': the scenario file the points vary (or a base in every variant of one axis)");

  std::vector<const YAML::Node*> where;  // per axis, for messages
  for (const auto& g : groups)
    for (std::size_t k = 0; k < g.keys.size(); ++k) {
      if (std::find(d.axes.begin(), d.axes.end(), g.keys[k]) != d.axes.end())
        top.fail_at(g.at[k], g.keys[k], "varies in two places of the sweep");
      d.axes.push_back(g.keys[k]);
      where.push_back(&g.at[k]);
    }
  // The product of the groups, the last group fastest.
  std::vector<std::size_t> index(groups.size(), 0);
  for (int id = 0;; ++id) {
    SweepPoint p;
    p.id = id;
    std::vector<std::string> overrides = d.set;
    std::string point_base = d.base;
    const std::vector<YAML::Node>* variant_at = nullptr;  // the point's variants, for messages
    for (std::size_t gi = 0; gi < groups.size(); ++gi) {
      const Group& g = groups[gi];
      if (g.named) {
        for (std::size_t k = 0; k < g.keys.size(); ++k) p.values.emplace_back(g.keys[k], g.rows[index[gi]][k]);
        overrides.insert(overrides.end(), g.sets[index[gi]].begin(), g.sets[index[gi]].end());
        if (!g.bases[index[gi]].empty()) point_base = g.bases[index[gi]];
        variant_at = &g.origins[index[gi]];
        continue;
      }
      for (std::size_t k = 0; k < g.keys.size(); ++k) {
        p.values.emplace_back(g.keys[k], g.rows[index[gi]][k]);
        overrides.push_back(g.keys[k] + "=" + g.rows[index[gi]][k]);
      }
    }
    try {
      p.scenario = load_scenario(point_base, overrides);
    } catch (const InputError& e) {
      // Blame the sweep file: the axis (or set key) whose value the scenario refused.
      const std::string msg = e.what();
      if (variant_at)  // a variant's key: its entry, variants.AXIS.LABEL
        for (std::size_t k = 0; k < variant_at->size(); ++k)
          for (const auto& kv : (*variant_at)[k])
            if (msg.find("--set " + kv.first.as<std::string>()) != std::string::npos)
              origin->fail((*variant_at)[k], "variants." + d.axes[k] + "." + p.values[k].second, msg);
      for (std::size_t a = 0; a < d.axes.size(); ++a)
        if (msg.find("--set " + d.axes[a]) != std::string::npos ||
            msg.find(d.axes[a] + ":") != std::string::npos)
          origin->fail(*where[a], d.axes[a], "at " + p.values[a].second + ": " + msg);
      for (std::size_t s = 0; s < d.set.size(); ++s)
        if (msg.find("--set " + d.set[s].substr(0, d.set[s].find('='))) != std::string::npos)
          origin->fail(set_at[s], "set." + d.set[s].substr(0, d.set[s].find('=')), msg);
      origin->fail(root, "", "point " + std::to_string(id) + ": " + msg);
    }
    p.scenario_yaml = scenario_yaml(p.scenario);
    p.hash = text_hash(p.scenario_yaml);
    sweep.points.push_back(std::move(p));
    if (sweep.points.size() > static_cast<std::size_t>(kMaxPoints)) top.fail_here("more than a million points");
    std::size_t gi = groups.size();
    while (gi > 0 && ++index[gi - 1] == groups[gi - 1].rows.size()) index[--gi] = 0;
    if (gi == 0) break;
  }
  return sweep;
}

}  // namespace carry::sandbox
