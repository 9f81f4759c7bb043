// carry sweep: the same results.csv whichever way the points were run (one worker,
// two, two shards merged), resuming, a signal that keeps the completed runs, bad
// sweep files located to file:line:col, and the statistics against hand values.

#include <catch2/catch.hpp>
#include <nlohmann/json.hpp>

#include <csignal>
#include <filesystem>
#include <fstream>
#include <regex>

#include "sandbox/experiments/aggregate.h"
#include "sandbox/experiments/sweep.h"
#include "test_support.h"

using carry::test::read_text;
using carry::test::run_carry;
using carry::test::source_path;
using carry::test::temp_dir;
using Catch::Matchers::WithinAbs;

namespace {

std::string q(const std::string& s) { return "'" + s + "'"; }

const std::string kSmall = source_path("tests/data/sweeps/small.yaml");

}  // namespace

TEST_CASE("experiments: results.csv is byte-identical with -j1, -j2 and two shards merged", "[experiments][sweep]") {
  const std::string a = temp_dir("sweep_j1"), b = temp_dir("sweep_j2"), c = temp_dir("sweep_shards");
  const auto one = run_carry("sweep " + q(kSmall) + " --out " + q(a) + " -j 1");
  INFO(one.output);
  REQUIRE(one.exit_code == 0);
  REQUIRE(run_carry("sweep " + q(kSmall) + " --out " + q(b) + " -j 2").exit_code == 0);
  REQUIRE(run_carry("sweep " + q(kSmall) + " --out " + q(c) + " -j 1 --shard 1/2").exit_code == 0);
  REQUIRE(run_carry("sweep " + q(kSmall) + " --out " + q(c) + " -j 1 --shard 2/2").exit_code == 0);
  REQUIRE(run_carry("sweep --aggregate " + q(c)).exit_code == 0);
  const std::string results = read_text(a + "/results.csv");
  // 2 teams x 2 gain pairs x 3 seeds, a header and a row each.
  CHECK(std::count(results.begin(), results.end(), '\n') == 13);
  CHECK(results == read_text(b + "/results.csv"));
  CHECK(results == read_text(c + "/results.csv"));
  CHECK(read_text(a + "/aggregate.csv") == read_text(c + "/aggregate.csv"));
  // Every run folder holds a manifest whose resolved scenario `carry run` runs to the same result.
  const auto manifest = nlohmann::json::parse(read_text(a + "/runs/00007/manifest.json"));
  CHECK(manifest.at("hash").get<std::string>().size() == 16);
  const std::string again = temp_dir("sweep_rerun");
  REQUIRE(run_carry("run " + q(a + "/runs/00007/scenario.yaml") + " --out " + q(again)).exit_code == 0);
  const auto s1 = nlohmann::json::parse(read_text(a + "/runs/00007/summary.json"));
  const auto s2 = nlohmann::json::parse(read_text(again + "/summary.json"));
  CHECK(s1.at("final_drift") == s2.at("final_drift"));
  CHECK(s1.at("total_rotation") == s2.at("total_rotation"));
}

TEST_CASE("experiments: a second call skips the complete runs and redoes an unfinished one", "[experiments][sweep]") {
  const std::string dir = temp_dir("sweep_resume");
  REQUIRE(run_carry("sweep " + q(kSmall) + " --out " + q(dir) + " -j 2").exit_code == 0);
  const std::string first = read_text(dir + "/results.csv");
  // Run 3 was interrupted, run 5 never wrote its summary.
  auto s = nlohmann::json::parse(read_text(dir + "/runs/00003/summary.json"));
  s["interrupted"] = true;
  std::ofstream(dir + "/runs/00003/summary.json") << s.dump(2);
  std::filesystem::remove(dir + "/runs/00005/summary.json");
  const auto r = run_carry("sweep " + q(kSmall) + " --out " + q(dir) + " -j 2");
  INFO(r.output);
  CHECK(r.exit_code == 0);
  CHECK(r.output.find("2 ran, 10 complete already, 0 failed") != std::string::npos);
  CHECK(read_text(dir + "/results.csv") == first);
}

TEST_CASE("experiments: a signal keeps the completed runs, and the sweep resumes to the same results",
          "[experiments][sweep][signal]") {
  const std::string dir = temp_dir("sweep_signal"), whole = temp_dir("sweep_whole");
  // 16 runs of paper_n3's 100 s, stopped once one is complete.
  const std::string file = temp_dir("sweep_signal_file") + "/long.yaml";
  std::ofstream(file) << "base: " << source_path("assets/scenarios/paper_n3.yaml") << "\n"
                      << "set: {simulation.duration: 100}\ngrid: {controller.k: [0.15, 0.3]}\nseeds: 8\n";
  const int pid = carry::test::spawn_carry({"sweep", file, "--out", dir, "-j", "2"}, dir + "_log.txt");
  // Signalled once the first run is complete (a sleep would race a slow build).
  REQUIRE(carry::test::wait_until([&] { return std::filesystem::exists(dir + "/runs/00000/summary.json"); }));
  kill(pid, SIGINT);
  const auto e = carry::test::wait_carry(pid);
  INFO(read_text(dir + "_log.txt"));
  CHECK(e.exit_code == 128 + SIGINT);
  const std::string partial = read_text(dir + "/results.csv");
  const auto rows = std::count(partial.begin(), partial.end(), '\n') - 1;
  CHECK(rows > 0);
  CHECK(rows < 16);
  REQUIRE(run_carry("sweep " + q(file) + " --out " + q(dir) + " -j 2").exit_code == 0);
  REQUIRE(run_carry("sweep " + q(file) + " --out " + q(whole) + " -j 2").exit_code == 0);
  CHECK(read_text(dir + "/results.csv") == read_text(whole + "/results.csv"));
}

TEST_CASE("experiments: bad sweep files exit 2 naming file, line and key", "[experiments][sweep][bad-input]") {
  int n = 0;
  for (const auto& f : std::filesystem::directory_iterator(source_path("tests/data/bad_sweeps"))) {
    std::ifstream in(f.path());
    std::string first;
    std::getline(in, first);
    std::smatch m;
    REQUIRE(std::regex_search(first, m, std::regex("# expect: (\\S+) (\\d+)")));
    const auto r = run_carry("sweep " + q(f.path().string()) + " --out " + q(temp_dir("bad_sweep")));
    INFO(f.path() << " said: " << r.output);
    CHECK(r.exit_code == 2);
    CHECK(r.output.find(f.path().filename().string() + ":" + std::string(m[2]) + ":") != std::string::npos);
    CHECK(r.output.find(std::string(m[1])) != std::string::npos);
    ++n;
  }
  CHECK(n >= 8);
}

TEST_CASE("experiments: Wilson interval and Student's t against tabulated values", "[experiments][stats]") {
  double lo = 0, hi = 0;
  // 8 of 10: Wilson 95 % = [0.4902, 0.9433] (Newcombe 1998, method 3).
  carry::sandbox::wilson_interval(8, 10, lo, hi);
  CHECK_THAT(lo, WithinAbs(0.4902, 1e-4));
  CHECK_THAT(hi, WithinAbs(0.9433, 1e-4));
  carry::sandbox::wilson_interval(0, 20, lo, hi);
  CHECK(lo == 0.0);
  CHECK_THAT(hi, WithinAbs(0.1611, 1e-4));
  CHECK_THAT(carry::sandbox::t_quantile_95(9), WithinAbs(2.262, 1e-3));
  CHECK_THAT(carry::sandbox::t_quantile_95(60), WithinAbs(2.000, 2e-3));
  CHECK_THAT(carry::sandbox::t_quantile_95(1000), WithinAbs(1.962, 2e-3));
}

TEST_CASE("experiments: grid, zip and seeds expand to their product, the seeds fastest", "[experiments][sweep]") {
  const auto sweep = carry::sandbox::load_sweep(kSmall);
  REQUIRE(sweep.points.size() == 12);
  CHECK(sweep.def.axes == std::vector<std::string>{"robots", "controller.k", "controller.k_i", "simulation.seed"});
  CHECK(sweep.points[4].values[1].second == "0.4");
  CHECK(sweep.points[4].values[2].second == "0.02");
  CHECK(sweep.points[4].values[3].second == "2");
  CHECK(sweep.points[4].scenario.controller.gains.params.number("k") == 0.4);
  CHECK(sweep.points[4].scenario.simulation.seed == 2);
  CHECK(sweep.points[7].scenario.robots.attach.size() == 6);
  // Seeds through the placement: two seeds of one cell, two teams.
  CHECK(sweep.points[6].scenario.robots.attach != sweep.points[7].scenario.robots.attach);
  CHECK(sweep.points[6].hash != sweep.points[7].hash);
}

TEST_CASE("experiments: named variants expand to their product, each label its overrides and base",
          "[experiments][sweep]") {
  const auto sweep = carry::sandbox::load_sweep(source_path("tests/data/sweeps/variants.yaml"));
  REQUIRE(sweep.points.size() == 8);
  CHECK(sweep.def.axes == std::vector<std::string>{"law", "team", "simulation.seed"});
  // law slowest, then team, the seeds fastest.
  const std::vector<std::pair<std::string, std::string>> cells = {
      {"pi", "three"}, {"pi", "three"}, {"pi", "six"}, {"pi", "six"},
      {"composite", "three"}, {"composite", "three"}, {"composite", "six"}, {"composite", "six"}};
  for (std::size_t k = 0; k < 8; ++k) {
    INFO("point " << k);
    const auto& p = sweep.points[k];
    CHECK(p.values[0].second == cells[k].first);
    CHECK(p.values[1].second == cells[k].second);
    CHECK(p.values[2].second == std::to_string(k % 2 + 1));
    CHECK(p.scenario.controller.gains.law == cells[k].first);
    CHECK(p.scenario.robots.attach.size() == (cells[k].second == "six" ? 6u : 3u));
    CHECK(p.scenario.simulation.duration == 20.0);  // set: applies under every variant and base
  }
  CHECK(sweep.points[4].scenario.controller.gains.params.number("k") == 0.3);
  CHECK(sweep.def.table.present);
  CHECK(sweep.def.table.counts.size() == 2);
  CHECK(sweep.def.table.medians == std::vector<std::string>{"final_drift", "time_within_5pct"});
}

TEST_CASE("experiments: plots of a metric against one axis and a success heat map over two, PNG and SVG",
          "[experiments][plots]") {
  const std::string base = source_path("assets/scenarios/paper_n3.yaml");
  const std::string one = temp_dir("sweep_plot1"), two = temp_dir("sweep_plot2");
  std::ofstream(one + "/s.yaml") << "base: " << base << "\nset: {simulation.duration: 10}\n"
                                 << "grid: {controller.k: [0.2, 0.4]}\nseeds: 2\nmetrics: [final_drift]\n";
  std::ofstream(two + "/s.yaml") << "base: " << base << "\nset: {simulation.duration: 10}\n"
                                 << "grid: {controller.k: [0.2, 0.4], controller.k_i: [0.01, 0.02]}\n";
  REQUIRE(run_carry("sweep " + q(one + "/s.yaml") + " --out " + q(one + "/out")).exit_code == 0);
  REQUIRE(run_carry("sweep " + q(two + "/s.yaml") + " --out " + q(two + "/out")).exit_code == 0);
  const auto is_png = [](const std::string& path) { return read_text(path).rfind("\x89PNG\r\n\x1a\n", 0) == 0; };
  CHECK(is_png(one + "/out/plots/final_drift_vs_controller_k.png"));
  CHECK(is_png(one + "/out/plots/success_vs_controller_k.png"));
  const std::string svg = read_text(one + "/out/plots/final_drift_vs_controller_k.svg");
  CHECK(svg.find("<svg") != std::string::npos);
  CHECK(is_png(two + "/out/plots/success_controller_k_controller_k_i.png"));
  CHECK(read_text(two + "/out/plots/success_controller_k_controller_k_i.svg").find("<svg") != std::string::npos);
}

TEST_CASE("experiments: zipped keys are one axis of the plots", "[experiments][plots]") {
  // A grid of one key and a zip of two: two plot axes, so a heat map and each metric
  // against each, the zip's values joined ("0.2, 0.01"), its series "k, k_i = 0.2, 0.01".
  const std::string base = source_path("assets/scenarios/paper_n3.yaml");
  const std::string dir = temp_dir("sweep_plot_zip");
  std::ofstream(dir + "/s.yaml") << "base: " << base << "\nset: {simulation.duration: 5}\n"
                                 << "grid: {task.v_des: [0.1, 0.15]}\n"
                                 << "zip: {controller.k: [0.2, 0.4], controller.k_i: [0.01, 0.02]}\n"
                                 << "seeds: 1\nmetrics: [final_drift]\n";
  REQUIRE(run_carry("sweep " + q(dir + "/s.yaml") + " --out " + q(dir + "/out")).exit_code == 0);
  const auto is_png = [](const std::string& path) { return read_text(path).rfind("\x89PNG\r\n\x1a\n", 0) == 0; };
  CHECK(is_png(dir + "/out/plots/success_task_v_des_controller_k__controller_k_i.png"));
  CHECK(is_png(dir + "/out/plots/final_drift_vs_controller_k__controller_k_i.png"));
  CHECK(is_png(dir + "/out/plots/final_drift_vs_task_v_des.png"));
  CHECK(read_text(dir + "/out/plots/final_drift_vs_task_v_des.svg").find("<svg") != std::string::npos);
}

TEST_CASE("experiments: every shipped sweep file expands into valid points", "[experiments][sweep]") {
  namespace fs = std::filesystem;
  int files = 0;
  for (const auto& e : fs::directory_iterator(source_path("assets/sweeps"))) {
    if (e.path().extension() != ".yaml") continue;
    INFO(e.path());
    const carry::sandbox::Sweep s = carry::sandbox::load_sweep(e.path().string());
    CHECK_FALSE(s.points.empty());
    ++files;
  }
  CHECK(files >= 6);
}
