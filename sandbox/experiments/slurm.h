#pragma once
// Beyond one machine, on an existing engine: an sbatch job-array script whose task I
// of N runs `carry sweep FILE --shard I/N`; `carry sweep --aggregate DIR` merges them.

#include <string>

#include "sandbox/experiments/sweep.h"

namespace carry::sandbox {

struct SlurmJob {
  int tasks = 1;                  ///< array tasks, each one shard
  double seconds_per_run = 1.0;   ///< measured on one point
  std::string carry_path;         ///< the carry executable, absolute
  std::string sweep_path, out_dir;
};

/// The time limit of one task: its share of the runs at the measured speed, twice
/// over, plus five minutes, as HH:MM:SS.
std::string task_time_limit(const Sweep& sweep, const SlurmJob& job);

/// The sbatch script.
std::string slurm_script(const Sweep& sweep, const SlurmJob& job);

}  // namespace carry::sandbox
