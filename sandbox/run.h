#pragma once
// One whole run: a Scenario stepped to its duration, telemetry and summary written.

#include <atomic>
#include <string>

#include "sandbox/scenario.h"
#include "sandbox/summary.h"

namespace carry::sandbox {

struct RunOptions {
  std::string out_dir = ".";                    ///< created if missing
  const std::atomic<bool>* stop = nullptr;      ///< set (by a signal handler) to stop early
};

struct RunResult {
  RunInfo info;
  std::string summary_json;  ///< what summary.json holds
  std::string telemetry_path, summary_path;  ///< "" where not written
};

/// Throws std::runtime_error when an output cannot be written.
RunResult run_scenario(const Scenario& scenario, const RunOptions& options);

}  // namespace carry::sandbox
