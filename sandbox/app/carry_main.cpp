// The carry command line: run and validate scenarios.
// Exit codes: 0 success, 2 bad input (file, value or option), 1 runtime failure,
// 128 + signal when interrupted (outputs so far are still valid).

#include <CLI/CLI.hpp>

#include <opencv2/core.hpp>

#include <atomic>
#include <cctype>
#include <cmath>
#include <cstdio>
#include <csignal>
#include <filesystem>
#include <iostream>

#include "sandbox/model/input_error.h"
#include "sandbox/run/route.h"
#include "sandbox/run/run.h"
#include "sandbox/app/viewer.h"
#include "sandbox/model/scenario_loader.h"
#include "sandbox/simulation/breakdown.h"
#include "sandbox/model/version.h"

namespace {

std::atomic<bool> g_stop{false};
volatile std::sig_atomic_t g_signal = 0;

void on_signal(int sig) {
  g_signal = sig;
  g_stop.store(true);
}

constexpr int kBadInput = 2;
constexpr int kRuntimeFailure = 1;

// "1280x720" -> size; even sides of at least 320x240 (H.264 wants even sizes).
cv::Size parse_size(const std::string& text) {
  int w = 0, h = 0;
  char x = 0, extra = 0;
  if (std::sscanf(text.c_str(), "%d%c%d%c", &w, &x, &h, &extra) != 3 || (x != 'x' && x != 'X'))
    throw carry::sandbox::InputError("--size " + text + ": expected WIDTHxHEIGHT, e.g. 1280x720");
  if (w < 320 || h < 240 || w > 7680 || h > 4320 || w % 2 || h % 2)
    throw carry::sandbox::InputError("--size " + text +
                                     ": width and height must be even, from 320x240 to 7680x4320");
  return {w, h};
}

// CLI11's PositiveNumber names the range up to DBL_MAX in its message; say it plainly.
const CLI::Validator kPositive(
    [](std::string& text) {
      double v = 0.0;
      char extra = 0;
      if (std::sscanf(text.c_str(), "%lf%c", &v, &extra) != 1 || !(v > 0.0) || !std::isfinite(v))
        return "must be a number > 0, got " + text;
      return std::string();
    },
    "POSITIVE");

// The writer makes H.264 in an MP4 container; another extension would make FFmpeg
// pick another container, which browsers and slides do not play.
void require_mp4(const std::string& path) {
  std::string ext = std::filesystem::path(path).extension().string();
  for (char& c : ext) c = static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
  if (ext != ".mp4")
    throw carry::sandbox::InputError("--video " + path + ": the video is an H.264 MP4; give a file name ending in .mp4");
}

std::string default_out_dir(const std::string& scenario) {
  return (std::filesystem::path("out") / std::filesystem::path(scenario).stem()).string();
}

}  // namespace

int main(int argc, char** argv) {
  using namespace carry::sandbox;
  CLI::App app{"carry: decentralized collective transport sandbox (Farivarnejad & Berman)"};
  app.set_version_flag("--version", std::string("carry ") + kVersion);
  app.require_subcommand(1);
  app.footer(
      "Exit codes: 0 success, 2 bad input (scenario file, value or option), 1 runtime failure,\n"
      "128+N when stopped by signal N (the outputs written so far stay valid).\n"
      "Scenario format: docs/scenarios.md. Run 'carry COMMAND --help' for a command's options.");

  std::string scenario_path, out_dir;
  std::vector<std::string> overrides;

  auto* run = app.add_subcommand(
      "run", "Simulate a scenario; write telemetry.csv and summary.json into --out, print the summary");
  run->add_option("scenario", scenario_path, "Scenario file (YAML)")->required();
  run->add_option("--out", out_dir, "Output folder (created if missing); default out/<scenario name>");
  run->add_option("--set", overrides,
                  "Override a scenario value, e.g. --set controller.k=0.3 (repeatable; value in YAML syntax)")
      ->allow_extra_args(false);
  std::string video_path, size_text = "1280x720";
  double fps = 30.0, speed = 10.0;
  bool follow = false, no_charts = false, figures = false;
  run->add_option("--video", video_path, "Also write an annotated H.264 MP4 to this file (name ending in .mp4)");
  run->add_option("--fps", fps, "Video frames per second")->default_val(30.0)->check(CLI::Range(0.1, 240.0));
  run->add_option("--size", size_text, "Video frame size WIDTHxHEIGHT")->default_val("1280x720");
  run->add_option("--speed", speed, "Simulated seconds per second of video")
      ->default_val(10.0)->check(kPositive);
  run->add_flag("--follow", follow, "Video camera follows the payload instead of framing the whole run");
  run->add_flag("--no-charts", no_charts, "Video without the strip charts");
  run->add_flag("--figures", figures,
                "Also write the paper-style figures snapshots.png, timeseries.png, estimates.png into --out");

  auto* fig = app.add_subcommand(
      "figures", "Simulate a scenario and write only the paper-style PNG figures into --out");
  fig->add_option("scenario", scenario_path, "Scenario file (YAML)")->required();
  fig->add_option("--out", out_dir, "Output folder (created if missing); default out/<scenario name>");
  fig->add_option("--set", overrides, "Override a scenario value (repeatable)")->allow_extra_args(false);

  auto* plan = app.add_subcommand(
      "plan", "Plan the scenario's goal lines to task.goal with OMPL; write plan.json and plan.png into --out");
  plan->add_option("scenario", scenario_path, "Scenario file (YAML) with task.goal and a planner block")->required();
  plan->add_option("--out", out_dir, "Output folder (created if missing); default out/<scenario name>");
  plan->add_option("--set", overrides, "Override a scenario value (repeatable)")->allow_extra_args(false);

  auto* view = app.add_subcommand("view", "Open the interactive sandbox window on a scenario (press h for help)");
  view->add_option("scenario", scenario_path, "Scenario file (YAML)")->required();
  view->add_option("--set", overrides, "Override a scenario value (repeatable)")->allow_extra_args(false);
  carry::sandbox::ViewOptions view_options;
  std::string view_size = "1280x720", view_center;
  view->add_option("--size", view_size, "Window frame size WIDTHxHEIGHT")->default_val("1280x720");
  view->add_option("--speed", view_options.time_scale, "Simulated seconds per wall-clock second at the start")
      ->default_val(10.0)->check(kPositive);
  view->add_option("--save", view_options.save_path, "Where 's' saves the edited scenario (default NAME_edited.yaml)");
  view->add_option("--record", view_options.record_prefix, "Prefix of the MP4s 'm' records (default NAME_view)");
  view->add_option("--center", view_center, "Camera centre X,Y in metres at the start (default: fit the course)");
  view->add_option("--scale", view_options.scale, "Camera pixels per metre at the start (default: fit the course)")
      ->check(kPositive);
  view->add_option("--quit-after", view_options.quit_after, "Close after this many wall seconds (for benchmarks)")
      ->check(CLI::NonNegativeNumber);
  view->add_flag("--report-fps", view_options.report_fps, "Print the frames per second drawn on exit");

  auto* validate = app.add_subcommand("validate", "Check a scenario file without running it");
  validate->add_option("scenario", scenario_path, "Scenario file (YAML)")->required();
  validate->add_option("--set", overrides, "Override a scenario value before checking (repeatable)")
      ->allow_extra_args(false);

  // "carry bogus" would otherwise read "A subcommand is required".
  if (argc > 1 && argv[1][0] != '-') {
    std::string names;
    bool known = false;
    for (const CLI::App* sub : app.get_subcommands([](const CLI::App*) { return true; })) {
      known = known || sub->get_name() == argv[1];
      names += (names.empty() ? "" : ", ") + sub->get_name();
    }
    if (!known) {
      std::cerr << "error: unknown command '" << argv[1] << "' (commands: " << names << "; see carry --help)\n";
      return kBadInput;
    }
  }
  try {
    app.parse(argc, argv);
  } catch (const CLI::ParseError& e) {
    const int code = app.exit(e);
    return code == 0 ? 0 : kBadInput;
  }

  try {
    const Scenario scenario = load_scenario(scenario_path, overrides);
    if (validate->parsed()) {
      std::cout << scenario_path << ": ok (" << scenario.robots.attach.size() << " robots, "
                << scenario.controller.gains.law
                << " controller, " << scenario.simulation.duration << " s)\n";
      return 0;
    }
    if (view->parsed()) {
      const cv::Size size = parse_size(view_size);
      view_options.width = size.width;
      view_options.height = size.height;
      if (!view_center.empty()) {
        double x = 0, y = 0;
        char extra = 0;
        if (std::sscanf(view_center.c_str(), "%lf,%lf%c", &x, &y, &extra) != 2)
          throw InputError("--center " + view_center + ": expected X,Y in metres, e.g. 10,0");
        view_options.has_center = true;
        view_options.center = {x, y};
      }
      return carry::sandbox::run_viewer(scenario, view_options);
    }
    if (plan->parsed()) {
      if (!scenario.planner.enabled)
        throw InputError(scenario_path + ": has no planner block (and task.goal) to plan with");
      const carry::planning::Plan p = plan_route(scenario);
      const std::string dir = out_dir.empty() ? default_out_dir(scenario_path) : out_dir;
      std::cout << plan_json(p).dump() << "\n";
      for (const auto& f : write_plan(scenario, p, dir)) std::cerr << "wrote " << f << "\n";
      return 0;
    }
    RunOptions options;
    options.out_dir = out_dir.empty() ? default_out_dir(scenario_path) : out_dir;
    options.stop = &g_stop;
    Scenario to_run = scenario;
    if (fig->parsed()) {
      options.figures = true;
      to_run.outputs.telemetry.clear();
      to_run.outputs.summary.clear();
    } else {
      options.figures = figures;
      if (!video_path.empty()) {
        require_mp4(video_path);
        VideoOptions v;
        v.path = video_path;
        v.fps = fps;
        v.speed = speed;
        const cv::Size size = parse_size(size_text);
        v.width = size.width;
        v.height = size.height;
        v.follow = follow;
        v.charts = !no_charts;
        options.video = v;
      }
    }
    std::signal(SIGINT, on_signal);
    std::signal(SIGTERM, on_signal);
    const RunResult r = run_scenario(to_run, options);
    if (!fig->parsed()) std::cout << r.summary_json;
    if (!r.telemetry_path.empty()) std::cerr << "wrote " << r.telemetry_path << "\n";
    if (!r.summary_path.empty()) std::cerr << "wrote " << r.summary_path << "\n";
    if (!r.video_path.empty())
      std::cerr << "wrote " << r.video_path << " (" << r.video_frames << " frames)\n";
    for (const auto& f : r.figure_paths) std::cerr << "wrote " << f << "\n";
    if (r.info.welds_failed) {
      std::cerr << "error: the welds came apart at t = " << r.info.stopped_at << " s (a robot more than "
                << kWeldFailure << " m from its attachment point): Box2D's solver did not hold "
                << scenario.robots.attach.size() << " welded robots with " << scenario.simulation.velocity_iterations
                << " velocity iterations; set simulation.attachment: rigid (exact for a rigid team), or raise "
                   "simulation.velocity_iterations (16 holds 200 robots on the paper's payload)\n";
      return kRuntimeFailure;
    }
    if (r.info.diverged) {
      std::cerr << "error: the simulation diverged (non-finite state) at t = " << r.info.stopped_at
                << " s; reduce simulation.dt or the gains\n";
      return kRuntimeFailure;
    }
    if (r.info.interrupted) {
      std::cerr << "interrupted: outputs hold the run up to the signal\n";
      return 128 + static_cast<int>(g_signal);
    }
    return 0;
  } catch (const carry::planning::PlanningError& e) {
    std::cerr << "error: planning " << scenario_path << ": " << e.what() << "\n";
    return e.input_error() ? kBadInput : kRuntimeFailure;
  } catch (const InputError& e) {
    std::cerr << "error: " << e.what() << "\n";
    return kBadInput;
  } catch (const std::exception& e) {
    std::cerr << "error: " << e.what() << "\n";
    return kRuntimeFailure;
  }
}
