#include "sandbox/experiments/aggregate.h"

#include <algorithm>
#include <cctype>
#include <cstdlib>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <map>
#include <sstream>
#include <stdexcept>
#include <vector>

#include "sandbox/experiments/sweep.h"
#include "sandbox/experiments/sweep_runner.h"
#include "sandbox/model/atomic_file.h"
#include "sandbox/model/law_docs.h"
#include "sandbox/recording/summary_json.h"
#include "sandbox/run/drawing.h"
#include "video/plot_data.h"

namespace carry::sandbox {

namespace fs = std::filesystem;

namespace {

// A summary metric's name with its unit, for a plot's axis: "max_drift [m]" (summary.h).
std::string with_unit(const std::string& metric) {
  static const std::vector<std::pair<std::string, std::string>> units = {
      {"final_drift", "m"}, {"max_drift", "m"}, {"final_sigma_x", "m"}, {"path_length", "m"},
      {"obstacles.min_clearance", "m"}, {"route.max_deviation", "m"}, {"route.final_deviation", "m"},
      {"prediction.error_norm", "m"}, {"prediction.simulated_error_norm", "m"}, {"max_attachment_error", "m"},
      {"total_rotation", "rad"}, {"max_rotation", "rad"}, {"total_rotation_deg", "deg"},
      {"prediction.theta_ss_deg", "deg"}, {"prediction.simulated_theta_deg", "deg"},
      {"final_speed", "m/s"}, {"final_speed_error", "m/s"}, {"final_velocity_error", "m/s"}, {"final_v_des", "m/s"},
      {"final_angular_velocity", "rad/s"}, {"time_within_5pct", "s"}, {"goal.time", "s"}, {"stalled_since", "s"},
      {"simulated_time", "s"}, {"wall_seconds", "s"}, {"obstacles.contact_impulse", "N s"},
      {"estimates.coulomb_sum_norm", "N"}, {"estimates.viscous_sum", "N s/m"}};
  for (const auto& [name, unit] : units)
    if (name == metric) return metric + " [" + unit + "]";
  return metric;
}

// A sweep axis with the units its law or sensor tables declare: "controller.k [N s/m]";
// zipped keys each with theirs, "controller.k [N s/m], controller.k_i [N/m]".
std::string axis_label(const std::string& axis) {
  std::string label;
  for (std::size_t from = 0; from < axis.size();) {
    const std::size_t to = std::min(axis.find(", ", from), axis.size());
    const std::string key = axis.substr(from, to - from), unit = key_unit(key);
    label += (label.empty() ? "" : ", ") + key + (unit.empty() ? "" : " [" + unit + "]");
    from = to + 2;
  }
  return label;
}

// Fields that differ between two runs of the same scenario, or are not results.
const std::vector<std::string> kNotMetrics = {"program", "version", "scenario", "seed", "wall_seconds",
                                              "realtime_factor"};

const Json* lookup(const Json& j, const std::string& dotted) {
  const Json* at = &j;
  std::size_t from = 0;
  while (true) {
    const std::size_t dot = dotted.find('.', from);
    const std::string key = dotted.substr(from, dot == std::string::npos ? std::string::npos : dot - from);
    if (!at->is_object() || !at->contains(key)) return nullptr;
    at = &(*at)[key];
    if (dot == std::string::npos) return at;
    from = dot + 1;
  }
}

std::string cell(const Json* v) {
  if (!v || v->is_null()) return "";
  if (v->is_string()) return v->get<std::string>();
  return v->dump();
}

std::string csv(const std::string& s) {
  if (s.find_first_of(",\"\n") == std::string::npos) return s;
  std::string q = "\"";
  for (char c : s) q += c == '"' ? std::string("\"\"") : std::string(1, c);
  return q + "\"";
}

std::string number(double x) {
  if (!std::isfinite(x)) return "";
  char buf[32];
  std::snprintf(buf, sizeof buf, "%.10g", x);
  return buf;
}

struct Stats {
  std::size_t n = 0;
  double mean = NAN, sd = NAN, median = NAN, min = NAN, max = NAN, ci_lo = NAN, ci_hi = NAN;
};

bool holds(const Json* v, const std::string& op, const std::string& want) {
  if (!v) return false;
  if (v->is_number() && want != "true" && want != "false" && want != "null") {
    const double a = v->get<double>(), b = std::stod(want);
    return op == "==" ? a == b : op == "!=" ? a != b : op == "<" ? a < b : op == "<=" ? a <= b : op == ">" ? a > b : a >= b;
  }
  const bool equal = v->dump() == want || (v->is_string() && v->get<std::string>() == want);
  return op == "==" ? equal : op == "!=" ? !equal : false;
}

template <class Rows>
Stats stats(const Rows& rows, const std::string& metric) {
  std::vector<double> x;
  for (const auto* r : rows) {
    const Json* v = lookup(r->summary, metric);
    if (v && (v->is_number() || v->is_boolean())) x.push_back(v->is_boolean() ? double(v->get<bool>()) : v->get<double>());
  }
  Stats s;
  s.n = x.size();
  if (s.n == 0) return s;
  s.mean = 0;
  for (double v : x) s.mean += v;
  s.mean /= s.n;
  std::sort(x.begin(), x.end());
  s.median = s.n % 2 ? x[s.n / 2] : 0.5 * (x[s.n / 2 - 1] + x[s.n / 2]);
  s.min = x.front();
  s.max = x.back();
  if (s.n > 1) {
    double ss = 0;
    for (double v : x) ss += (v - s.mean) * (v - s.mean);
    s.sd = std::sqrt(ss / (s.n - 1));
    const double half = t_quantile_95(static_cast<int>(s.n) - 1) * s.sd / std::sqrt(static_cast<double>(s.n));
    s.ci_lo = s.mean - half;
    s.ci_hi = s.mean + half;
  }
  return s;
}

}  // namespace

double t_quantile_95(int df) {
  static const double t[] = {12.706, 4.303, 3.182, 2.776, 2.571, 2.447, 2.365, 2.306, 2.262, 2.228,
                             2.201,  2.179, 2.160, 2.145, 2.131, 2.120, 2.110, 2.101, 2.093, 2.086,
                             2.080,  2.074, 2.069, 2.064, 2.060, 2.056, 2.052, 2.048, 2.045, 2.042};
  if (df < 1) return NAN;
  if (df <= 30) return t[df - 1];
  return 1.96 + 2.4 / df;  // within 0.002 of the exact quantile beyond 30
}

void wilson_interval(int k, int n, double& lo, double& hi) {
  if (n <= 0) {
    lo = hi = NAN;
    return;
  }
  const double z = 1.96, p = static_cast<double>(k) / n, z2n = z * z / n;
  const double centre = (p + z2n / 2) / (1 + z2n);
  const double half = z * std::sqrt(p * (1 - p) / n + z2n / (4 * n)) / (1 + z2n);
  lo = std::max(0.0, centre - half);
  hi = std::min(1.0, centre + half);
}

AggregateReport aggregate_sweep(const std::string& dir, const Drawing* drawing) {
  std::ifstream in(fs::path(dir) / "sweep.json");
  if (!in) throw std::runtime_error(dir + ": no sweep.json (not a sweep folder)");
  const Json sweep = Json::parse(in);
  std::vector<std::string> axes = sweep.at("axes").get<std::vector<std::string>>();
  std::vector<std::string> metrics = sweep.at("metrics").get<std::vector<std::string>>();

  struct Row {
    int id = 0;
    std::vector<std::string> values;
    Json summary;
    bool success = false;
  };
  std::vector<Row> rows;
  AggregateReport report;
  std::ostringstream missing;  // missing.csv: the points without a complete run, and why
  missing << "run,folder,state";
  for (const auto& a : axes) missing << "," << csv(a);
  missing << "\n";
  for (const auto& p : sweep.at("points")) {
    ++report.points;
    const int id = p.at("id").get<int>();
    const std::string rdir = run_dir(dir, id);
    const std::string state = run_state(rdir, p.at("hash").get<std::string>());
    if (state != "complete") {
      report.missing.push_back({id, state});
      missing << id << "," << csv(fs::relative(rdir, dir).string()) << "," << state;
      for (const auto& a : axes) missing << "," << csv(p.at("values").value(a, ""));
      missing << "\n";
      continue;
    }
    std::ifstream s(fs::path(rdir) / "summary.json");
    Row r;
    r.id = id;
    r.summary = Json::parse(s);
    for (const auto& a : axes) r.values.push_back(p.at("values").value(a, ""));
    r.success = sweep.at("success").empty() ? r.summary.value("completed", false) : true;
    for (const auto& c : sweep.at("success"))
      r.success = r.success && holds(lookup(r.summary, c.at("field").get<std::string>()), c.at("op").get<std::string>(),
                                     c.at("value").get<std::string>());
    rows.push_back(std::move(r));
  }
  report.complete = static_cast<int>(rows.size());
  if (metrics.empty()) {  // every scalar of the summaries, in summary order
    for (const auto& f : summary_fields())
      if (std::find(kNotMetrics.begin(), kNotMetrics.end(), f) == kNotMetrics.end())
        for (const auto& r : rows)
          if (lookup(r.summary, f)) {
            metrics.push_back(f);
            break;
          }
  }

  std::ostringstream out;
  out << "run";
  for (const auto& a : axes) out << "," << csv(a);
  for (const auto& m : metrics) out << "," << csv(m);
  out << ",success\n";
  for (const auto& r : rows) {
    out << r.id;
    for (const auto& v : r.values) out << "," << csv(v);
    for (const auto& m : metrics) out << "," << csv(cell(lookup(r.summary, m)));
    out << "," << (r.success ? "true" : "false") << "\n";
  }
  report.results_path = (fs::path(dir) / "results.csv").string();
  write_file_atomically(report.results_path, out.str());
  report.missing_path = (fs::path(dir) / "missing.csv").string();
  if (report.missing.empty())
    fs::remove(report.missing_path);
  else
    write_file_atomically(report.missing_path, missing.str());

  // Cells: the axis values but the seed's, in order of first appearance.
  std::vector<std::size_t> cell_axes;
  for (std::size_t a = 0; a < axes.size(); ++a)
    if (axes[a] != "simulation.seed") cell_axes.push_back(a);
  std::vector<std::vector<std::string>> cells;
  std::map<std::vector<std::string>, std::vector<const Row*>> members;
  for (const auto& r : rows) {
    std::vector<std::string> key;
    for (std::size_t a : cell_axes) key.push_back(r.values[a]);
    if (!members.count(key)) cells.push_back(key);
    members[key].push_back(&r);
  }
  std::map<std::string, std::vector<Stats>> band;  // per metric, per cell in order
  struct Rate {
    double rate, lo, hi;
    int runs;
  };
  std::vector<Rate> rate;  // per cell in order
  std::ostringstream ag;
  for (std::size_t a : cell_axes) ag << csv(axes[a]) << ",";
  ag << "metric,count,mean,sd,median,min,max,ci95_lo,ci95_hi,runs,successes,success_rate,wilson_lo,wilson_hi\n";
  for (const auto& key : cells) {
    const auto& rs = members[key];
    int successes = 0;
    for (const Row* r : rs) successes += r->success;
    double wlo = 0, whi = 0;
    wilson_interval(successes, static_cast<int>(rs.size()), wlo, whi);
    for (const auto& m : metrics) {
      const Stats st = stats(rs, m);
      band[m].push_back(st);
      for (const auto& v : key) ag << csv(v) << ",";
      ag << csv(m) << "," << st.n << "," << number(st.mean) << "," << number(st.sd) << "," << number(st.median) << ","
         << number(st.min) << "," << number(st.max) << "," << number(st.ci_lo) << "," << number(st.ci_hi) << ","
         << rs.size() << "," << successes << "," << number(double(successes) / rs.size()) << "," << number(wlo) << ","
         << number(whi) << "\n";
    }
    rate.push_back({static_cast<double>(successes) / rs.size(), wlo, whi, static_cast<int>(rs.size())});
  }
  report.aggregate_path = (fs::path(dir) / "aggregate.csv").string();
  write_file_atomically(report.aggregate_path, ag.str());
  if (cells.empty() || !drawing) return report;

  // Plots: each metric against the sweep's one axis, with its 95 % band, and the success
  // rate against it (Wilson band); with two axes, each metric against each axis (a line
  // per value of the other) and the success rate as a heat map. Zipped keys are one axis.
  const fs::path plots = fs::path(dir) / "plots";
  fs::create_directories(plots);
  auto stem = [&](const std::string& name) {
    std::string s = name;
    for (char& c : s)
      if (!std::isalnum(static_cast<unsigned char>(c)) && c != '_' && c != '-') c = '_';
    return (plots / s).string();
  };
  const std::string title = fs::path(sweep.at("sweep_file").get<std::string>()).stem().string();
  // Axes that vary together (a zip's keys) are one axis of the plots: their values joined,
  // "4.0, 72", under their names joined. Two axes go together when each value of one
  // comes with one value of the other in every cell.
  const auto linked = [&](std::size_t p, std::size_t q) {
    std::map<std::string, std::string> pq, qp;
    for (const auto& key : cells) {
      const auto a = pq.emplace(key[p], key[q]).first, b = qp.emplace(key[q], key[p]).first;
      if (a->second != key[q] || b->second != key[p]) return false;
    }
    return true;
  };
  std::vector<std::vector<std::size_t>> groups;  // positions in a cell's key
  for (std::size_t p = 0; p < cell_axes.size(); ++p) {
    auto g = std::find_if(groups.begin(), groups.end(), [&](const auto& gr) { return linked(p, gr[0]); });
    if (g == groups.end()) groups.push_back({p});
    else g->push_back(p);
  }
  std::vector<std::string> plot_axes;  // names, one per group
  for (const auto& g : groups) {
    std::string name;
    for (std::size_t p : g) name += (name.empty() ? "" : ", ") + axes[cell_axes[p]];
    plot_axes.push_back(name);
  }
  std::vector<std::vector<std::string>> plot_cells;  // per cell, one value per group
  for (const auto& key : cells) {
    std::vector<std::string> v;
    for (const auto& g : groups) {
      std::string joined;
      for (std::size_t p : g) joined += (joined.empty() ? "" : ", ") + key[p];
      v.push_back(joined);
    }
    plot_cells.push_back(v);
  }
  auto point = [&](std::size_t c, std::size_t axis, double mean, double lo, double hi, int n) {
    video::BandPoint b;
    b.label = plot_cells[c][axis];
    char* end = nullptr;
    b.x = std::strtod(b.label.c_str(), &end);
    b.numeric = end && *end == '\0' && !b.label.empty();
    b.mean = mean;
    b.lo = std::isfinite(lo) ? lo : mean;
    b.hi = std::isfinite(hi) ? hi : mean;
    b.count = n;
    return b;
  };
  if (plot_axes.size() == 1) {
    const std::string& axis = plot_axes[0];
    for (const auto& m : metrics) {
      video::BandPlot plot{title + ": " + m + " against " + axis + " (mean, 95 % interval)", axis_label(axis),
                           with_unit(m), {{}}};
      bool any = false;
      for (std::size_t c = 0; c < cells.size(); ++c) {
        const Stats& st = band[m][c];
        any = any || st.n > 0;
        plot.series[0].points.push_back(point(c, 0, st.mean, st.ci_lo, st.ci_hi, st.n));
      }
      if (any) for (auto& f : drawing->band_plot(plot, stem(m + "_vs_" + axis))) report.plots.push_back(f);
    }
    video::BandPlot success{title + ": success rate against " + axis + " (Wilson 95 %)", axis_label(axis),
                            "success rate", {{}}};
    for (std::size_t c = 0; c < cells.size(); ++c)
      success.series[0].points.push_back(point(c, 0, rate[c].rate, rate[c].lo, rate[c].hi, rate[c].runs));
    for (auto& f : drawing->band_plot(success, stem("success_vs_" + axis))) report.plots.push_back(f);
  } else if (plot_axes.size() == 2) {
    // Each metric against each axis, one line per value of the other.
    for (int along = 0; along < 2; ++along) {
      const int other = 1 - along;
      const std::string& axis = plot_axes[along];
      const std::string& by = plot_axes[other];
      std::vector<std::string> values;  // of the other axis, in cell order
      for (const auto& key : plot_cells)
        if (std::find(values.begin(), values.end(), key[other]) == values.end()) values.push_back(key[other]);
      for (const auto& m : metrics) {
        video::BandPlot plot{title + ": " + m + " against " + axis + " (mean, 95 % interval)", axis_label(axis),
                             with_unit(m), {}};
        bool any = false;
        for (const auto& v : values) {
          // "noise = 0.02"; of zipped keys "k, k_i = 0.2, 0.01"
          std::string short_by;
          for (std::size_t from = 0; from < by.size();) {
            const std::size_t to = std::min(by.find(", ", from), by.size());
            const std::string name = by.substr(from, to - from);
            short_by += (short_by.empty() ? "" : ", ") + name.substr(name.find_last_of('.') + 1);
            from = to + 2;
          }
          video::BandSeries series{short_by + " = " + v, {}};
          for (std::size_t c = 0; c < cells.size(); ++c) {
            if (plot_cells[c][other] != v) continue;
            const Stats& st = band[m][c];
            any = any || st.n > 0;
            series.points.push_back(point(c, along, st.mean, st.ci_lo, st.ci_hi, st.n));
          }
          plot.series.push_back(std::move(series));
        }
        if (any) for (auto& f : drawing->band_plot(plot, stem(m + "_vs_" + axis))) report.plots.push_back(f);
      }
    }
  }
  if (plot_axes.size() == 2) {
    video::HeatMap map;
    map.title = title + ": success rate (runs)";
    map.x_label = plot_axes[0];
    map.y_label = plot_axes[1];
    for (const auto& key : plot_cells) {
      if (std::find(map.xs.begin(), map.xs.end(), key[0]) == map.xs.end()) map.xs.push_back(key[0]);
      if (std::find(map.ys.begin(), map.ys.end(), key[1]) == map.ys.end()) map.ys.push_back(key[1]);
    }
    map.rate.assign(map.ys.size(), std::vector<double>(map.xs.size(), NAN));
    map.runs.assign(map.ys.size(), std::vector<int>(map.xs.size(), 0));
    for (std::size_t c = 0; c < cells.size(); ++c) {
      const auto x = std::find(map.xs.begin(), map.xs.end(), plot_cells[c][0]) - map.xs.begin();
      const auto y = std::find(map.ys.begin(), map.ys.end(), plot_cells[c][1]) - map.ys.begin();
      map.rate[y][x] = rate[c].rate;
      map.runs[y][x] = rate[c].runs;
    }
    const std::string name = stem("success_" + map.x_label + "_" + map.y_label);
    map.x_label = axis_label(map.x_label);
    map.y_label = axis_label(map.y_label);
    for (auto& f : drawing->heat_map(map, name)) report.plots.push_back(f);
  }
  return report;
}

}  // namespace carry::sandbox
