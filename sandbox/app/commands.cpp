#include "sandbox/app/commands.h"

#include <cctype>
#include <cmath>
#include <chrono>
#include <cstdio>
#include <filesystem>
#include <iostream>
#include <map>
#include <sstream>

#include "sandbox/app/drawing_module.h"
#include "sandbox/app/output_folder.h"
#include "sandbox/experiments/aggregate.h"
#include "sandbox/experiments/slurm.h"
#include "sandbox/experiments/sweep_folder.h"
#include "sandbox/experiments/sweep_runner.h"
#include "sandbox/model/atomic_file.h"
#include "sandbox/model/engine_limits.h"
#include "sandbox/model/input_error.h"
#include "sandbox/model/law_docs.h"
#include "sandbox/model/scenario_loader.h"
#include "sandbox/run/route.h"
#include "sandbox/run/run.h"
#include "sandbox/simulation/breakdown.h"

namespace carry::sandbox {

namespace {

// "1280x720" -> width, height; even sides of at least 320x240 (H.264 wants even sizes).
std::pair<int, int> parse_size(const std::string& text) {
  int w = 0, h = 0;
  char x = 0, extra = 0;
  if (std::sscanf(text.c_str(), "%d%c%d%c", &w, &x, &h, &extra) != 3 || (x != 'x' && x != 'X'))
    throw InputError("--size " + text + ": expected WIDTHxHEIGHT, e.g. 1280x720");
  if (w < 320 || h < 240 || w > 7680 || h > 4320 || w % 2 || h % 2)
    throw InputError("--size " + text + ": width and height must be even, from 320x240 to 7680x4320");
  return {w, h};
}

// The writer makes H.264 in an MP4 container; another extension would make FFmpeg
// pick another container, which browsers and slides do not play.
void require_mp4(const std::string& path) {
  std::string ext = std::filesystem::path(path).extension().string();
  for (char& c : ext) c = static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
  if (ext != ".mp4") throw InputError("--video " + path + ": the video is an H.264 MP4; give a file name ending in .mp4");
}

std::string out_dir_of(const CommandArgs& c) {
  if (!c.out_dir.empty()) return c.out_dir;
  return (std::filesystem::path("out") / std::filesystem::path(c.scenario_path).stem()).string();
}

}  // namespace

int validate_command(const CommandArgs& c) {
  const Scenario s = load_scenario(c.scenario_path, c.overrides);
  std::cout << c.scenario_path << ": ok (" << s.robots.attach.size() << " robots, " << s.controller.gains.law
            << " controller, " << s.simulation.duration << " s)\n";
  return 0;
}

int laws_command() {
  std::cout << law_tables_markdown();
  return 0;
}

int view_command(const CommandArgs& c, ViewArgs v) {
  const Scenario s = load_scenario(c.scenario_path, c.overrides);
  std::tie(v.options.width, v.options.height) = parse_size(v.size);
  if (!v.center.empty()) {
    double x = 0, y = 0;
    char extra = 0;
    if (std::sscanf(v.center.c_str(), "%lf,%lf%c", &x, &y, &extra) != 2)
      throw InputError("--center " + v.center + ": expected X,Y in metres, e.g. 10,0");
    v.options.has_center = true;
    v.options.center = {x, y};
  }
  return view_from_module(s, v.options);
}

int plan_command(const CommandArgs& c, StopFlag& stop) {
  const Scenario s = load_scenario(c.scenario_path, c.overrides);
  if (!s.planner.enabled) throw InputError(c.scenario_path + ": has no planner block (and task.goal) to plan with");
  const planning::Plan p = plan_route(s, &stop.stop);
  std::cout << plan_json(p).dump() << "\n";
  for (const auto& f : write_plan(s, p, out_dir_of(c), &drawing_module())) std::cerr << "wrote " << f << "\n";
  return 0;
}

namespace {

// "11 of 24 runs missing (DIR/missing.csv): interrupted 2; not started 4, 6, 8, ..."
void say_missing(const AggregateReport& g, bool shard) {
  if (g.missing.empty()) return;
  std::map<std::string, std::vector<int>> by_state;
  for (const auto& m : g.missing) by_state[m.state].push_back(m.id);
  std::cerr << g.missing.size() << " of " << g.points << " runs missing (" << g.missing_path << "):";
  const char* sep = " ";
  for (const auto& [state, ids] : by_state) {
    std::cerr << sep << state;
    for (std::size_t i = 0; i < ids.size() && i < 8; ++i) std::cerr << (i ? ", " : " ") << ids[i];
    if (ids.size() > 8) std::cerr << ", ... (" << ids.size() << ")";
    sep = "; ";
  }
  std::cerr << "\n";
  if (shard) std::cerr << "(other shards' runs included: merge with --aggregate once every shard has ended)\n";
}

}  // namespace

int sweep_command(const SweepArgs& a, StopFlag& stop) {
  if (!a.aggregate_dir.empty()) {
    const AggregateReport g = aggregate_sweep(a.aggregate_dir, drawing_for_plots);
    std::cerr << g.complete << " of " << g.points << " runs complete; wrote " << g.results_path << " and "
              << g.aggregate_path;
    if (!g.table_paths.empty()) std::cerr << " and " << g.table_paths.back();
    std::cerr << "\n";
    say_missing(g, false);
    return 0;
  }
  if (a.sweep_path.empty()) throw InputError("carry sweep: give a sweep file, or --aggregate DIR");
  const Sweep sweep = load_sweep(a.sweep_path);
  const std::string out = a.out_dir.empty()
                              ? (std::filesystem::path("out") / std::filesystem::path(a.sweep_path).stem()).string()
                              : a.out_dir;
  SweepOptions o;
  o.out_dir = out;
  o.jobs = a.jobs;
  o.stop = &stop.stop;
  o.command_line = a.command_line;
  o.force = a.force;
  if (sweep.def.video || sweep.def.figures) o.drawing = &drawing_module();  // loaded before the workers fork
  if (!a.shard.empty()) parse_shard(a.shard, "--shard", o);
  if (a.emit_slurm) {
    const auto lock = lock_sweep_folder(out, 1, 1, true, a.command_line);
    claim_sweep_folder(out, sweep, a.force, a.command_line);
    SlurmJob job;
    job.tasks = a.tasks > 0 ? a.tasks : std::max(1, static_cast<int>((sweep.points.size() + 9) / 10));
    job.sweep_path = std::filesystem::absolute(a.sweep_path).string();
    job.out_dir = std::filesystem::absolute(out).string();
    job.carry_path = std::filesystem::read_symlink("/proc/self/exe").string();
    // One point, timed, to size the tasks' time limit.
    const std::string probe = (std::filesystem::path(out) / "slurm" / "timing_run").string();
    RunOptions r;
    r.out_dir = probe;
    r.progress = false;
    r.drawing = o.drawing;
    const auto t0 = std::chrono::steady_clock::now();
    run_scenario(sweep.points.front().scenario, r);
    job.seconds_per_run = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
    const std::string path = (std::filesystem::path(out) / "sweep.sbatch").string();
    write_file_atomically(path, slurm_script(sweep, job));
    std::cerr << "wrote " << path << ": " << sweep.points.size() << " runs in " << job.tasks << " array tasks, "
              << task_time_limit(sweep, job) << " each at most (one run took " << job.seconds_per_run << " s)\n";
    return 0;
  }
  const SweepReport r = run_sweep(sweep, o);
  if (!r.taken_over.empty()) std::cerr << "note: took over a stale lock (" << r.taken_over << ")\n";
  std::cerr << sweep.points.size() << " points";
  if (o.shards > 1) std::cerr << ", shard " << o.shard << "/" << o.shards << " has " << r.selected;
  std::cerr << ": " << r.ran << " ran, " << r.skipped << " complete already, " << r.failed << " failed\n";
  const AggregateReport g = aggregate_sweep(out, drawing_for_plots);
  std::cerr << "wrote " << g.results_path << " and " << g.aggregate_path << " (" << g.complete << " of " << g.points
            << " runs complete)";
  if (!g.plots.empty()) std::cerr << " and " << g.plots.size() << " plots in " << out << "/plots";
  if (!g.table_paths.empty()) std::cerr << "; the table: " << g.table_paths.back();
  std::cerr << "\n";
  say_missing(g, o.shards > 1);
  if (r.interrupted) {
    std::cerr << "interrupted: the completed runs are kept; run the same command again to resume\n";
    return 128 + static_cast<int>(stop.signal);
  }
  return r.failed > 0 ? kRuntimeFailure : 0;
}

void parse_shard(const std::string& text, const std::string& what, SweepOptions& o) {
  char slash = 0, extra = 0;
  if (std::sscanf(text.c_str(), "%d%c%d%c", &o.shard, &slash, &o.shards, &extra) != 3 || slash != '/' ||
      o.shards < 1 || o.shard < 1 || o.shard > o.shards)
    throw InputError(what + " " + text + ": expected I/N with 1 <= I <= N, e.g. 2/8");
}

std::optional<VideoOptions> video_options(const RunArgs& a, const Scenario& s) {
  if (a.video_path.empty()) return std::nullopt;
  require_mp4(a.video_path);
  if (!std::isfinite(a.fps) || !std::isfinite(a.speed)) throw InputError("--fps and --speed must be finite numbers");
  const double frames = s.simulation.duration * a.fps / a.speed;
  if (frames > limits::kMaxFrames) {
    std::ostringstream msg;
    msg << "--speed " << a.speed << ", --fps " << a.fps << ": the video would have " << frames
        << " frames, more than 1e6; raise --speed or lower --fps";
    throw InputError(msg.str());
  }
  VideoOptions v;
  v.path = a.video_path;
  v.fps = a.fps;
  v.speed = a.speed;
  std::tie(v.width, v.height) = parse_size(a.size);
  v.follow = a.follow;
  v.charts = !a.no_charts;
  v.full_rays = a.full_rays;
  return v;
}

int run_command(const CommandArgs& c, const RunArgs& a, StopFlag& stop) {
  Scenario s = load_scenario(c.scenario_path, c.overrides);
  RunOptions options;
  options.out_dir = out_dir_of(c);
  refuse_another_run(options.out_dir, s.outputs.summary, c.scenario_path, c.overrides, a.force);
  options.stop = &stop.stop;
  options.figures = a.figures || a.figures_only;
  if (a.figures_only) {
    s.outputs.telemetry.clear();
    s.outputs.summary.clear();
  } else {
    options.video = video_options(a, s);
  }
  if (options.figures || options.video) options.drawing = &drawing_module();  // only a drawn output loads it
  const RunResult r = run_scenario(s, options);
  if (!a.figures_only) std::cout << r.summary_json;
  if (!r.telemetry_path.empty()) std::cerr << "wrote " << r.telemetry_path << "\n";
  if (!r.summary_path.empty()) std::cerr << "wrote " << r.summary_path << "\n";
  if (!r.video_path.empty()) std::cerr << "wrote " << r.video_path << " (" << r.video_frames << " frames)\n";
  for (const auto& f : r.figure_paths) std::cerr << "wrote " << f << "\n";
  if (r.info.welds_failed) {
    std::cerr << "error: the welds came apart at t = " << r.info.stopped_at << " s (a robot more than "
              << kWeldFailure << " m from its attachment point): Box2D's solver did not hold "
              << s.robots.attach.size() << " welded robots with " << s.simulation.velocity_iterations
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
    return 128 + static_cast<int>(stop.signal);
  }
  return 0;
}

}  // namespace carry::sandbox
