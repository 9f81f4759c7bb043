#include "sandbox/experiments/sweep.h"

#include <algorithm>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <sstream>

#include "sandbox/experiments/sweep_axes.h"
#include "sandbox/model/input_error.h"
#include "sandbox/model/scenario_loader.h"
#include "sandbox/model/scenario_writer.h"
#include "sandbox/model/yaml_reader.h"
#include "sandbox/recording/summary_json.h"

namespace carry::sandbox {

namespace {

using sweep_axes::Group;
using sweep_axes::kMaxPoints;
using sweep_axes::yaml_text;

void flatten(const Json& j, const std::string& prefix, std::vector<std::string>& out) {
  for (const auto& [k, v] : j.items()) {
    const std::string key = prefix.empty() ? k : prefix + "." + k;
    if (v.is_object())
      flatten(v, key, out);
    else if (!v.is_array() && !v.is_string())
      out.push_back(key);
  }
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
  if (top.has("variants")) groups.push_back(sweep_axes::variants(top, folder));
  if (top.has("grid")) groups.push_back(sweep_axes::grid(top, "grid"));
  if (top.has("zip")) groups.push_back(sweep_axes::zip(top));
  if (top.has("random")) groups.push_back(sweep_axes::random_group(top));
  if (top.has("seeds")) groups.push_back(sweep_axes::seeds(top));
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
    if (!sweep_axes::next_index(index, [&](std::size_t gi) { return groups[gi].rows.size(); })) break;
  }
  return sweep;
}

}  // namespace carry::sandbox
