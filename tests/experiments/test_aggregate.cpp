// The aggregation on its own: every number of aggregate.csv recomputed here from
// results.csv (count, mean, sample deviation, median, extremes, the t interval of the mean,
// successes and their Wilson interval), for each point of a real sweep.

#include <catch2/catch.hpp>

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <functional>
#include <map>
#include <sstream>

#include "sandbox/drawing/video_drawing.h"
#include "sandbox/experiments/aggregate.h"
#include "sandbox/run/drawing.h"
#include "test_support.h"

using carry::test::read_text;
using carry::test::run_carry;
using carry::test::source_path;
using carry::test::temp_dir;

namespace {

// RFC 4180 as the tables write it: fields in double quotes may hold commas ("{count: 3, ...}").
std::vector<std::vector<std::string>> csv(const std::string& text) {
  std::vector<std::vector<std::string>> rows;
  std::stringstream in(text);
  for (std::string line; std::getline(in, line);) {
    std::vector<std::string> f(1);
    bool quoted = false;
    for (std::size_t i = 0; i < line.size(); ++i) {
      const char c = line[i];
      if (c == '"' && quoted && i + 1 < line.size() && line[i + 1] == '"') f.back() += '"', ++i;
      else if (c == '"') quoted = !quoted;
      else if (c == ',' && !quoted) f.emplace_back();
      else f.back() += c;
    }
    rows.push_back(f);
  }
  return rows;
}

double number(const std::string& x) { return x == "true" ? 1.0 : x == "false" ? 0.0 : std::stod(x); }

// The sweep file (relative to the source tree) run on two cores into a fresh folder `name`; the folder.
std::string swept(const std::string& file, const std::string& name) {
  const std::string dir = temp_dir(name);
  const auto r = run_carry("sweep '" + source_path(file) + "' --out '" + dir + "' -j 2");
  INFO(r.output);
  REQUIRE(r.exit_code == 0);
  return dir;
}

void check_close(const std::string& printed, double expected, const std::string& what) {
  INFO(what << ": printed " << printed << ", recomputed " << expected);
  CHECK(std::abs(number(printed) - expected) <= 1e-8 * std::max(1.0, std::abs(expected)));
}

}  // namespace

TEST_CASE("experiments: aggregate.csv is results.csv summed up by hand", "[experiments][aggregate]") {
  const std::string dir = swept("tests/data/sweeps/small.yaml", "aggregate");
  const auto results = csv(read_text(dir + "/results.csv"));
  const auto aggregate = csv(read_text(dir + "/aggregate.csv"));
  const auto& head = results.front();
  // run, the axes, simulation.seed, the metrics, success.
  const auto seed_col = std::find(head.begin(), head.end(), "simulation.seed") - head.begin();
  REQUIRE(seed_col < static_cast<long>(head.size()));
  const std::size_t axes = static_cast<std::size_t>(seed_col) - 1;
  REQUIRE(axes == 3);  // robots, controller.k, controller.k_i
  const auto& ahead = aggregate.front();
  REQUIRE(ahead[axes] == "metric");
  const auto col = [&](const std::string& name) {
    return static_cast<std::size_t>(std::find(ahead.begin(), ahead.end(), name) - ahead.begin());
  };
  std::size_t checked = 0;
  for (std::size_t a = 1; a < aggregate.size(); ++a) {
    const auto& row = aggregate[a];
    const std::string metric = row[axes];
    const std::size_t m = static_cast<std::size_t>(std::find(head.begin(), head.end(), metric) - head.begin());
    REQUIRE(m < head.size());
    std::vector<double> v;
    int runs = 0, successes = 0;
    for (std::size_t k = 1; k < results.size(); ++k) {
      if (!std::equal(row.begin(), row.begin() + static_cast<long>(axes), results[k].begin() + 1)) continue;
      ++runs;
      successes += results[k].back() == "true" ? 1 : 0;
      if (!results[k][m].empty()) v.push_back(number(results[k][m]));
    }
    INFO("point " << row[0] << " " << row[1] << " " << row[2] << ", " << metric);
    REQUIRE(runs == 3);  // three seeds a point
    const int n = static_cast<int>(v.size());
    CHECK(std::stoi(row[col("count")]) == n);
    CHECK(std::stoi(row[col("runs")]) == runs);
    CHECK(std::stoi(row[col("successes")]) == successes);
    double mean = 0.0, ss = 0.0;
    for (double x : v) mean += x / n;
    for (double x : v) ss += (x - mean) * (x - mean);
    const double sd = n > 1 ? std::sqrt(ss / (n - 1)) : 0.0;
    std::sort(v.begin(), v.end());
    const double median = n % 2 ? v[n / 2] : 0.5 * (v[n / 2 - 1] + v[n / 2]);
    const double half = n > 1 ? carry::sandbox::t_quantile_95(n - 1) * sd / std::sqrt(double(n)) : 0.0;
    check_close(row[col("mean")], mean, "mean");
    check_close(row[col("sd")], sd, "sd");
    check_close(row[col("median")], median, "median");
    check_close(row[col("min")], v.front(), "min");
    check_close(row[col("max")], v.back(), "max");
    check_close(row[col("ci95_lo")], mean - half, "ci95_lo");
    check_close(row[col("ci95_hi")], mean + half, "ci95_hi");
    double lo = 0, hi = 0;
    carry::sandbox::wilson_interval(successes, runs, lo, hi);
    check_close(row[col("success_rate")], double(successes) / runs, "success_rate");
    check_close(row[col("wilson_lo")], lo, "wilson_lo");
    check_close(row[col("wilson_hi")], hi, "wilson_hi");
    ++checked;
  }
  CHECK(checked == 4 * 4);  // 4 points x 4 metrics
}

TEST_CASE("experiments: table.csv is results.csv counted and its medians taken by hand", "[experiments][aggregate]") {
  const std::string dir = swept("tests/data/sweeps/variants.yaml", "table");
  const auto results = csv(read_text(dir + "/results.csv"));
  const auto table = csv(read_text(dir + "/table.csv"));
  const auto& head = results.front();
  const auto rcol = [&](const std::string& name) {
    const auto c = static_cast<std::size_t>(std::find(head.begin(), head.end(), name) - head.begin());
    REQUIRE(c < head.size());
    return c;
  };
  REQUIRE(table.front() == std::vector<std::string>{"law", "team", "runs", "successes", "success_rate", "wilson_lo",
                                                    "wilson_hi", "slow", "settled", "median final_drift",
                                                    "median time_within_5pct"});
  REQUIRE(table.size() == 1 + 4);
  for (std::size_t t = 1; t < table.size(); ++t) {
    const auto& row = table[t];
    INFO("cell " << row[0] << " " << row[1]);
    int runs = 0, successes = 0, slow = 0, settled = 0;
    std::vector<double> drift, settle;
    for (std::size_t k = 1; k < results.size(); ++k) {
      const auto& x = results[k];
      if (x[rcol("law")] != row[0] || x[rcol("team")] != row[1]) continue;
      ++runs;
      successes += x.back() == "true";
      slow += number(x[rcol("final_speed_error_fraction")]) > 0.005;
      if (!x[rcol("time_within_5pct")].empty()) ++settled, settle.push_back(number(x[rcol("time_within_5pct")]));
      drift.push_back(number(x[rcol("final_drift")]));
    }
    REQUIRE(runs == 2);
    CHECK(std::stoi(row[2]) == runs);
    CHECK(std::stoi(row[3]) == successes);
    double lo = 0, hi = 0;
    carry::sandbox::wilson_interval(successes, runs, lo, hi);
    check_close(row[5], lo, "wilson_lo");
    check_close(row[6], hi, "wilson_hi");
    CHECK(std::stoi(row[7]) == slow);
    CHECK(std::stoi(row[8]) == settled);
    check_close(row[9], 0.5 * (drift[0] + drift[1]), "median final_drift");  // two runs: their mean
    if (settle.empty())
      CHECK(row[10].empty());
    else
      check_close(row[10], settle.size() == 1 ? settle[0] : 0.5 * (settle[0] + settle[1]), "median settle");
  }
  // The Markdown table: a header, its rule and one line per cell, with the labels.
  const std::string md = read_text(dir + "/table.md");
  CHECK(md.find("| law | team | runs | success [95 % Wilson] | slow | settled |") == 0);
  CHECK(md.find("| composite | six | 2 |") != std::string::npos);
  CHECK(md.find("slow: `final_speed_error_fraction > 0.005`") != std::string::npos);
}

TEST_CASE("experiments: the core aggregates without drawing, the same tables, and plots with the video component",
          "[experiments][aggregate]") {
  namespace fs = std::filesystem;
  const std::string dir = swept("tests/data/sweeps/small.yaml", "aggregate_core");
  const std::string results = read_text(dir + "/results.csv"), aggregate = read_text(dir + "/aggregate.csv");
  fs::remove_all(dir + "/plots");
  const carry::sandbox::AggregateReport core = carry::sandbox::aggregate_sweep(dir);
  CHECK(core.plots.empty());
  CHECK_FALSE(fs::exists(dir + "/plots"));
  CHECK(read_text(dir + "/results.csv") == results);
  CHECK(read_text(dir + "/aggregate.csv") == aggregate);
  const carry::sandbox::AggregateReport drawn = carry::sandbox::aggregate_sweep(dir, &carry::sandbox::video_drawing());
  REQUIRE_FALSE(drawn.plots.empty());
  for (const auto& p : drawn.plots) CHECK(fs::file_size(p) > 1000);
}

namespace {

// A Drawing that keeps what it is asked to draw: the plots' data, checked without pixels.
struct KeptPlots : carry::sandbox::Drawing {
  mutable std::vector<carry::video::BandPlot> bands;
  mutable std::vector<carry::video::HeatMap> maps;
  std::unique_ptr<carry::sandbox::VideoOutput> video(const carry::sandbox::Scenario&, const carry::sandbox::VideoOptions&,
                                                     const std::atomic<bool>*) const override {
    return nullptr;
  }
  std::vector<std::string> figures(const carry::video::FigureData&, const std::string&) const override { return {}; }
  void plan_map(const carry::video::PlanFigureData&, const std::string&) const override {}
  std::vector<std::string> band_plot(const carry::video::BandPlot& p, const std::string& stem) const override {
    bands.push_back(p);
    return {stem + ".png"};
  }
  std::vector<std::string> heat_map(const carry::video::HeatMap& m, const std::string& stem) const override {
    maps.push_back(m);
    return {stem + ".png"};
  }
};

}  // namespace

TEST_CASE("experiments: the plots' axes carry the units of the laws' tables and of the metrics",
          "[experiments][aggregate][plots]") {
  const std::string dir = swept("tests/data/sweeps/small.yaml", "aggregate_units");
  KeptPlots kept;
  carry::sandbox::aggregate_sweep(dir, &kept);
  // Two axes (robots; k and k_i zipped): each metric against each, and the success heat map.
  REQUIRE(kept.maps.size() == 1);
  CHECK(kept.maps[0].x_label == "robots");
  CHECK(kept.maps[0].y_label == "controller.k [N s/m], controller.k_i [N/m]");
  std::map<std::string, std::string> y_of;  // metric plot's x label -> y label, one per metric
  for (const auto& b : kept.bands) y_of[b.x_label + " | " + b.y_label] = b.title;
  CHECK(y_of.count("controller.k [N s/m], controller.k_i [N/m] | final_drift [m]") == 1);
  CHECK(y_of.count("robots | total_rotation_deg [deg]") == 1);
  CHECK(y_of.count("robots | final_speed_error_fraction") == 1);  // a fraction: no unit
}

TEST_CASE("experiments: the drawing is asked for only when there are plots to draw", "[experiments][aggregate][plots]") {
  // Loading carry's drawing module takes a good part of a second: a sweep of seeds alone has no
  // axis to plot against and must not load it; one with axes asks once.
  int asked = 0;
  KeptPlots kept;
  const std::function<const carry::sandbox::Drawing*()> drawing = [&] {
    ++asked;
    return &kept;
  };
  const std::string seeds_dir = temp_dir("aggregate_seeds_only");
  const std::string file = seeds_dir + "/seeds.yaml";
  {
    std::ofstream f(file);
    f << "base: " << carry::test::source_path("assets/scenarios/paper_n6.yaml") << "\n"
      << "set: {simulation.duration: 1}\nseeds: 2\nmetrics: [final_drift]\n";
  }
  const auto r = carry::test::run_carry("sweep '" + file + "' --out '" + seeds_dir + "/out' -j 2");
  INFO(r.output);
  REQUIRE(r.exit_code == 0);
  const carry::sandbox::AggregateReport seeds = carry::sandbox::aggregate_sweep(seeds_dir + "/out", drawing);
  CHECK(seeds.complete == 2);
  CHECK(asked == 0);
  CHECK(seeds.plots.empty());

  const carry::sandbox::AggregateReport axes =
      carry::sandbox::aggregate_sweep(swept("tests/data/sweeps/small.yaml", "aggregate_lazy"), drawing);
  CHECK(asked == 1);
  CHECK_FALSE(axes.plots.empty());
  CHECK_FALSE(kept.bands.empty());
}
