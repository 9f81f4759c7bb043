#pragma once
// What watches a run, in the manner of ARGoS's loop functions: the telemetry CSV, the
// summary, the video and its extent, the figures and the progress line (recording/ and
// run/run.cpp). Every user of the simulation steps it through the one loop
// (run/step_loop.h), which calls these; the window steps the same loop and draws itself.

#include "sandbox/simulation/simulation.h"

namespace carry::sandbox {

/// How a run ended.
struct RunInfo {
  bool interrupted = false;  ///< stopped early by a signal
  bool diverged = false;     ///< stopped early: the state became non-finite
  bool welds_failed = false; ///< stopped early: a robot left its attachment point (kWeldFailure)
  bool stopped_by_observer = false;  ///< an observer's done() asked for the end
  double wall_seconds = 0.0;  ///< from the start to the end of every observer's end() [s]
  double stopped_at = 0.0;   ///< simulated time at the end [s]
};

class StepObserver {
 public:
  virtual ~StepObserver() = default;
  /// Once, before the first step, with the initial state.
  virtual void start(const Simulation&) {}
  /// After every physics step.
  virtual void step(const Simulation&) {}
  /// Asked after every step: true ends the run there (a goal of the observer's own).
  virtual bool done(const Simulation&) const { return false; }
  /// Once, after the last step, also when the run was interrupted or broke down.
  virtual void end(const Simulation&, const RunInfo&) {}
};

}  // namespace carry::sandbox
