#pragma once
// One sweep per output folder, one process per part of it.
//
// A folder belongs to the sweep whose resolved point set (every point's id and scenario
// hash, as DIR/sweep.json records them) it holds: another sweep is refused unless forced,
// and forcing removes the old sweep's files first, so that run folders are never mixed.
//
// While a sweep runs, DIR/sweep.lock is held with flock(2): exclusively by a whole
// sweep (and by --force or --emit-slurm), shared by each shard, which also holds
// DIR/locks/shard-I-of-N.lock exclusively. So shards of one Slurm array run side by
// side, while a second process for the same folder (or the same shard) is refused and
// told the holder's pid. The kernel drops a lock on any exit, SIGKILL included, so a lock
// file left behind by a dead process is only a record: it is detected and taken over.

#include <memory>
#include <string>

#include "sandbox/experiments/sweep.h"

namespace carry::sandbox {

/// Held for the lifetime of the object; released on destruction or process exit.
class SweepLock {
 public:
  ~SweepLock();
  SweepLock(const SweepLock&) = delete;
  SweepLock& operator=(const SweepLock&) = delete;
  /// What was found and taken over (a stale record of a process no longer running), or empty.
  const std::string& taken_over() const { return taken_over_; }

 private:
  friend std::unique_ptr<SweepLock> lock_sweep_folder(const std::string&, int, int, bool, const std::string&);
  SweepLock() = default;
  int folder_fd_ = -1, shard_fd_ = -1;
  int record_fd_ = -1;  ///< the lock file holding this process's record, once locked
  std::string taken_over_;
};

/// Locks DIR for shard I of N (1/1: the whole sweep). `exclusive` takes the folder alone
/// even for a shard (--force must). Throws InputError naming the holding process when
/// another holds it. The folder is created if missing.
std::unique_ptr<SweepLock> lock_sweep_folder(const std::string& out_dir, int shard, int shards, bool exclusive,
                                             const std::string& command_line);

/// Refuses (InputError) a folder that holds another sweep: a sweep.json whose points
/// differ from `sweep`'s, one that cannot be read, or run folders without a sweep.json.
/// With `force`, removes that sweep's files (sweep.json, runs/, the tables, plots/,
/// slurm/, sweep.sbatch) instead. Then writes DIR/sweep.json (file, text, axes, metrics,
/// success, points with hashes) and DIR/runs/. Call with the folder locked (exclusively
/// when forcing); concurrent shards claim one at a time.
void claim_sweep_folder(const std::string& out_dir, const Sweep& sweep, bool force, const std::string& command_line);

}  // namespace carry::sandbox
