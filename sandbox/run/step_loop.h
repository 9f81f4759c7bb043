#pragma once
// The one step loop: `carry run`, the window, sweeps, the benchmark and the tests
// all step a Simulation through it, with their observers attached. After every
// step it checks that the state can still be trusted (breakdown.h).

#include <atomic>
#include <chrono>
#include <vector>

#include "sandbox/simulation/step_observer.h"

namespace carry::sandbox {

class StepLoop {
 public:
  /// The loop steps `sim`, which must outlive it; observers are attached with add().
  explicit StepLoop(Simulation& sim) : sim_(sim) {}

  /// Attaches an observer (not owned; it must outlive the loop's use of it).
  void add(StepObserver& observer) { observers_.push_back(&observer); }

  /// Every observer's start(), once; step() does it if not yet done.
  void start();
  /// One physics step and every observer's step(); false once the run is over (the
  /// duration or goal reached, a breakdown, or an observer done), and then it steps no more.
  bool step();
  /// Every observer's end(), once, with the run's info.
  void end();
  /// start(), step() until the run is over or *stop is set, end().
  const RunInfo& run(const std::atomic<bool>* stop = nullptr);

  bool over() const { return over_; }
  const RunInfo& info() const { return info_; }
  const Simulation& simulation() const { return sim_; }

 private:
  Simulation& sim_;
  std::vector<StepObserver*> observers_;
  RunInfo info_;
  bool started_ = false, over_ = false, ended_ = false;
  std::chrono::steady_clock::time_point start_time_;
};

}  // namespace carry::sandbox
