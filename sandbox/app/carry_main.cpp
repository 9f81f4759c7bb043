// The carry command line: run and validate scenarios.
// Exit codes: 0 success, 2 bad input (file, value or option), 1 runtime failure,
// 128 + signal when interrupted (outputs so far are still valid).

#include <CLI/CLI.hpp>

#include <cmath>
#include <csignal>
#include <cstdio>
#include <iostream>

#include "sandbox/app/commands.h"
#include "sandbox/model/input_error.h"
#include "sandbox/model/version.h"
#include "planning/planner.h"

namespace {

carry::sandbox::StopFlag g_stop;

void on_signal(int sig) {
  g_stop.signal = sig;
  g_stop.stop.store(true);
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

  CommandArgs args;
  std::string& scenario_path = args.scenario_path;
  std::string& out_dir = args.out_dir;
  std::vector<std::string>& overrides = args.overrides;

  auto* run = app.add_subcommand(
      "run", "Simulate a scenario; write telemetry.csv and summary.json into --out, print the summary");
  run->add_option("scenario", scenario_path, "Scenario file (YAML)")->required();
  run->add_option("--out", out_dir, "Output folder (created if missing); default out/<scenario name>");
  run->add_option("--set", overrides,
                  "Override a scenario value, e.g. --set controller.k=0.3 (repeatable; value in YAML syntax)")
      ->allow_extra_args(false);
  RunArgs run_args;
  run->add_option("--video", run_args.video_path, "Also write an annotated H.264 MP4 to this file (name ending in .mp4)");
  run->add_option("--fps", run_args.fps, "Video frames per second")->default_val(30.0)->check(CLI::Range(0.1, 240.0));
  run->add_option("--size", run_args.size, "Video frame size WIDTHxHEIGHT")->default_val("1280x720");
  run->add_option("--speed", run_args.speed, "Simulated seconds per second of video")
      ->default_val(10.0)->check(kPositive);
  run->add_flag("--follow", run_args.follow, "Video camera follows the payload instead of framing the whole run");
  run->add_flag("--no-charts", run_args.no_charts, "Video without the strip charts");
  run->add_flag("--full-rays", run_args.full_rays,
                "Video draws each robot's range rays in full, not only the points they hit");
  run->add_flag("--figures", run_args.figures,
                "Also write the paper-style figures snapshots, timeseries, estimates (PNG, SVG, PDF) into --out");
  run->add_flag("--force", run_args.force, "Replace the outputs of another run (other scenario or --set) in --out");

  auto* fig = app.add_subcommand(
      "figures", "Simulate a scenario and write only the paper-style figures (PNG, SVG, PDF) into --out");
  fig->add_option("scenario", scenario_path, "Scenario file (YAML)")->required();
  fig->add_option("--out", out_dir, "Output folder (created if missing); default out/<scenario name>");
  fig->add_option("--set", overrides, "Override a scenario value (repeatable)")->allow_extra_args(false);
  fig->add_flag("--force", run_args.force, "Replace the outputs of another run (other scenario or --set) in --out");

  auto* plan = app.add_subcommand(
      "plan", "Plan the scenario's goal lines to task.goal with OMPL; write plan.json and plan.png into --out");
  plan->add_option("scenario", scenario_path, "Scenario file (YAML) with task.goal and a planner block")->required();
  plan->add_option("--out", out_dir, "Output folder (created if missing); default out/<scenario name>");
  plan->add_option("--set", overrides, "Override a scenario value (repeatable)")->allow_extra_args(false);

  auto* view = app.add_subcommand("view", "Open the interactive sandbox window on a scenario (press h for help)");
  view->add_option("scenario", scenario_path, "Scenario file (YAML)")->required();
  view->add_option("--set", overrides, "Override a scenario value (repeatable)")->allow_extra_args(false);
  ViewArgs view_args;
  ViewOptions& view_options = view_args.options;
  view->add_option("--size", view_args.size, "Window frame size WIDTHxHEIGHT")->default_val("1280x720");
  view->add_option("--speed", view_options.time_scale, "Simulated seconds per wall-clock second at the start")
      ->default_val(10.0)->check(kPositive);
  view->add_option("--save", view_options.save_path, "Where 's' saves the edited scenario (default NAME_edited.yaml)");
  view->add_option("--record", view_options.record_prefix, "Prefix of the MP4s 'm' records (default NAME_view)");
  view->add_option("--center", view_args.center, "Camera centre X,Y in metres at the start (default: fit the course)");
  view->add_option("--scale", view_options.scale, "Camera pixels per metre at the start (default: fit the course)")
      ->check(kPositive);
  view->add_option("--quit-after", view_options.quit_after, "Close after this many wall seconds (for benchmarks)")
      ->check(CLI::NonNegativeNumber);
  view->add_flag("--report-fps", view_options.report_fps, "Print the frames per second drawn on exit");
  view->add_flag("--paused", view_options.start_paused, "Open paused at t = 0 (space runs)");
  view->add_option("--pause-at", view_options.pause_at, "Pause when the simulated time reaches this [s]")
      ->check(CLI::NonNegativeNumber);
  view->add_flag("--report-state", view_options.report_state,
                 "Print, for each drawn frame, the status line and HUD lines that changed in it, and on exit the run's time, speed, speed error and status");

  auto* sweep = app.add_subcommand(
      "sweep", "Run an experiment file: every point on every core (or one shard), results.csv, aggregate.csv (and table.md when the file has a table) in --out");
  SweepArgs sweep_args;
  sweep->add_option("sweep", sweep_args.sweep_path, "Sweep file (YAML): base scenario, axes, seeds, metrics, success");
  sweep->add_option("--out", sweep_args.out_dir, "Output folder (created if missing); default out/<sweep name>");
  sweep->add_option("-j,--jobs", sweep_args.jobs, "Worker processes (default: every core)")->check(CLI::PositiveNumber);
  sweep->add_option("--shard", sweep_args.shard, "Run only part I of N of the points, e.g. 2/8 (Slurm arrays, GNU parallel)");
  sweep->add_flag("--emit-slurm", sweep_args.emit_slurm,
                  "Write --out/sweep.sbatch, an sbatch array script (one shard per task; its time limit from one timed run)");
  sweep->add_flag("--force", sweep_args.force,
                  "Replace another sweep held in --out (its run folders, tables and plots are removed first)");
  sweep->add_option("--tasks", sweep_args.tasks, "Array tasks for --emit-slurm (default: one per 10 runs)")
      ->check(CLI::PositiveNumber);
  sweep->add_option("--aggregate", sweep_args.aggregate_dir,
                    "Only merge: write results.csv, aggregate.csv (and the table) of a sweep folder (after shards)");

  auto* validate = app.add_subcommand("validate", "Check a scenario file without running it");
  validate->add_option("scenario", scenario_path, "Scenario file (YAML)")->required();
  validate->add_option("--set", overrides, "Override a scenario value before checking (repeatable)")
      ->allow_extra_args(false);

  auto* laws = app.add_subcommand(
      "laws", "List every registered control law, avoidance law and sensor block with its parameters (key, default, range, unit, meaning) as Markdown tables");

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
    if (validate->parsed()) return validate_command(args);
    if (laws->parsed()) return laws_command();
    if (view->parsed()) return view_command(args, view_args);
    std::signal(SIGINT, on_signal);
    std::signal(SIGTERM, on_signal);
    if (plan->parsed()) return plan_command(args, g_stop);
    if (sweep->parsed()) {
      for (int i = 0; i < argc; ++i) sweep_args.command_line += (i ? " " : "") + std::string(argv[i]);
      return sweep_command(sweep_args, g_stop);
    }
    run_args.figures_only = fig->parsed();
    return run_command(args, run_args, g_stop);
  } catch (const carry::planning::PlanningError& e) {
    if (e.kind() == carry::planning::PlanningError::Kind::Interrupted) {
      std::cerr << "interrupted while planning " << scenario_path << ": nothing was written\n";
      return 128 + static_cast<int>(g_stop.signal);
    }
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
