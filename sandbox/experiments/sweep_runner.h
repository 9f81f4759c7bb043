#pragma once
// Running a sweep: every point (or one shard of them) in its own run directory, on
// N worker processes, skipping the runs already complete for the same resolved
// scenario, so that a second call resumes. The folder is locked and claimed first
// (sweep_folder.h): another sweep's folder is refused unless forced, a second process
// on the same folder or shard is refused. The layout of DIR:
//
//   DIR/sweep.lock, DIR/locks/   held while a sweep or a shard runs
//   DIR/sweep.json            the sweep's manifest: file, axes, metrics, success, points
//   DIR/runs/NNNNN/           one per point: manifest.json (resolved scenario, its hash,
//                             carry's version, the command line), scenario.yaml (runnable
//                             by `carry run`), summary.json, and what outputs asks for
//   DIR/results.csv, DIR/aggregate.csv   from aggregate.h, over every complete run

#include <atomic>
#include <string>

#include "sandbox/experiments/sweep.h"

namespace carry::sandbox {

class Drawing;  // run/drawing.h

struct SweepOptions {
  std::string out_dir;                      ///< DIR
  int jobs = 0;                             ///< worker processes; 0: every core
  int shard = 1, shards = 1;                ///< run the points with id % shards == shard - 1
  const std::atomic<bool>* stop = nullptr;  ///< set by a signal: start no more runs
  bool progress = true;                     ///< a progress bar and ETA when stderr is a terminal
  std::string command_line;                 ///< recorded in the manifests and the lock
  bool force = false;                       ///< replace another sweep's folder (its files removed first)
  const Drawing* drawing = nullptr;         ///< draws the runs' videos and figures (run/drawing.h)
};

struct SweepReport {
  int selected = 0;   ///< points in this shard
  int skipped = 0;    ///< complete already, for the same resolved scenario
  int ran = 0;        ///< completed now
  int failed = 0;     ///< ended without a complete summary (error, crash or signal)
  bool interrupted = false;
  std::string taken_over;  ///< a stale lock record of a process no longer running, taken over
};

SweepReport run_sweep(const Sweep& sweep, const SweepOptions& options);

/// The folder of point `id` under DIR.
std::string run_dir(const std::string& out_dir, int id);
/// Whether that folder holds a complete run of the scenario with this hash.
bool run_complete(const std::string& dir, const std::string& hash);
/// "complete", or why not: "not started", "unfinished" (no whole summary: the worker
/// stopped or still runs), "interrupted", "another scenario", "unreadable manifest".
std::string run_state(const std::string& dir, const std::string& hash);

}  // namespace carry::sandbox
