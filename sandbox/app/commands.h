#pragma once
// The carry commands, one handler each; carry_main.cpp wires them to the command
// line and maps errors to exit codes (0 success, 2 bad input, 1 runtime failure,
// 128 + N when stopped by signal N).

#include <atomic>
#include <csignal>
#include <optional>
#include <string>
#include <vector>

#include "sandbox/app/viewer.h"
#include "sandbox/experiments/sweep_runner.h"
#include "sandbox/recording/video_options.h"

namespace carry::sandbox {

constexpr int kBadInput = 2;
constexpr int kRuntimeFailure = 1;

/// What every command takes: the scenario file, its --set overrides, --out.
struct CommandArgs {
  std::string scenario_path, out_dir;
  std::vector<std::string> overrides;
};

struct RunArgs {
  std::string video_path, size = "1280x720";
  double fps = 30.0, speed = 10.0;
  bool follow = false, no_charts = false, full_rays = false, figures = false;
  bool figures_only = false;  ///< `carry figures`: no telemetry, summary or video
  bool force = false;         ///< replace another run's outputs in --out
};

struct ViewArgs {
  ViewOptions options;
  std::string size = "1280x720", center;
};

/// A stop request (the signal handler sets both) for the commands that run long.
struct StopFlag {
  std::atomic<bool> stop{false};
  volatile std::sig_atomic_t signal = 0;
};

struct SweepArgs {
  std::string sweep_path, out_dir, shard, aggregate_dir, command_line;
  int jobs = 0;            ///< 0: every core
  bool emit_slurm = false;
  bool force = false;      ///< replace another sweep's folder
  int tasks = 0;           ///< array tasks for --emit-slurm; 0: one per 10 runs
};

/// "I/N" (1 <= I <= N) into o.shard and o.shards; `what` names the option in the message.
/// Throws InputError.
void parse_shard(const std::string& text, const std::string& what, SweepOptions& o);

/// The MP4 that `r` asks for (none without a video path), checked: a .mp4 name, finite fps and
/// speed, a size of even sides, at most 1e6 frames for the scenario's duration. Throws InputError.
std::optional<VideoOptions> video_options(const RunArgs& r, const Scenario& s);

int run_command(const CommandArgs& c, const RunArgs& r, StopFlag& stop);
int sweep_command(const SweepArgs& a, StopFlag& stop);
int plan_command(const CommandArgs& c, StopFlag& stop);
int view_command(const CommandArgs& c, ViewArgs v);
int validate_command(const CommandArgs& c);
/// `carry laws`: every registered law's parameters, as the tables of docs/scenarios.md.
int laws_command();

}  // namespace carry::sandbox
