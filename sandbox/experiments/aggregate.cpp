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

#include "sandbox/experiments/aggregate_plots.h"
#include "sandbox/experiments/sweep.h"
#include "sandbox/experiments/sweep_runner.h"
#include "sandbox/experiments/sweep_table.h"
#include "sandbox/model/atomic_file.h"
#include "sandbox/recording/summary_json.h"
#include "sandbox/run/drawing.h"

namespace carry::sandbox {

namespace fs = std::filesystem;

namespace {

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

const auto& csv = csv_field;
const auto& number = table_number;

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
  return aggregate_sweep(dir, [drawing] { return drawing; });
}

AggregateReport aggregate_sweep(const std::string& dir, const std::function<const Drawing*()>& drawing_for_plots) {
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

  if (sweep.contains("table")) {
    const Json& def = sweep.at("table");
    SweepTable table;
    for (std::size_t a : cell_axes) table.axes.push_back(axes[a]);
    for (const auto& c : def.at("counts")) {
      table.count_names.push_back(c.at("name").get<std::string>());
      table.count_conditions.push_back(c.at("text").get<std::string>());
    }
    table.median_fields = def.at("medians").get<std::vector<std::string>>();
    for (std::size_t i = 0; i < cells.size(); ++i) {
      const auto& rs = members[cells[i]];
      SweepTableRow row;
      row.cell = cells[i];
      row.runs = rate[i].runs;
      row.successes = static_cast<int>(std::lround(rate[i].rate * rate[i].runs));
      row.wilson_lo = rate[i].lo;
      row.wilson_hi = rate[i].hi;
      for (const auto& c : def.at("counts")) {
        int n = 0;
        for (const Row* r : rs)
          n += holds(lookup(r->summary, c.at("field").get<std::string>()), c.at("op").get<std::string>(),
                     c.at("value").get<std::string>());
        row.counts.push_back(n);
      }
      for (const auto& f : table.median_fields) row.medians.push_back(stats(rs, f).median);
      table.rows.push_back(row);
    }
    report.table_paths = write_sweep_table(table, dir);
  } else {
    fs::remove(fs::path(dir) / "table.csv");
    fs::remove(fs::path(dir) / "table.md");
  }
  if (cells.empty() || cell_axes.empty()) return report;  // plots are against an axis
  const Drawing* drawing = drawing_for_plots ? drawing_for_plots() : nullptr;
  if (!drawing) return report;

  AggregatedCells data;
  data.title = fs::path(sweep.at("sweep_file").get<std::string>()).stem().string();
  for (std::size_t a : cell_axes) data.axes.push_back(axes[a]);
  data.cells = cells;
  data.metrics = metrics;
  for (const auto& m : metrics)
    for (const Stats& st : band[m]) data.band[m].push_back({st.mean, st.ci_lo, st.ci_hi, static_cast<int>(st.n)});
  for (const Rate& r : rate) data.rate.push_back({r.rate, r.lo, r.hi, r.runs});
  report.plots = draw_sweep_plots(data, (fs::path(dir) / "plots").string(), *drawing);
  return report;
}

}  // namespace carry::sandbox
