#include "sandbox/run/step_loop.h"

#include "sandbox/simulation/breakdown.h"

namespace carry::sandbox {

void StepLoop::start() {
  if (started_) return;
  started_ = true;
  start_time_ = std::chrono::steady_clock::now();
  for (StepObserver* o : observers_) o->start(sim_);
  over_ = sim_.finished();
}

bool StepLoop::step() {
  start();
  if (over_) return false;
  sim_.step();
  const Breakdown broken = breakdown(sim_.world());
  if (broken != Breakdown::None) {  // the observers do not see a state that cannot be trusted
    info_.diverged = broken == Breakdown::Diverged;
    info_.welds_failed = broken == Breakdown::WeldsFailed;
    over_ = true;
    return false;
  }
  for (StepObserver* o : observers_) {
    o->step(sim_);
    if (o->done(sim_)) info_.stopped_by_observer = true;
  }
  over_ = sim_.finished() || info_.stopped_by_observer;
  return !over_;
}

void StepLoop::end() {
  if (ended_) return;
  start();
  ended_ = true;
  info_.stopped_at = sim_.world().time();
  for (StepObserver* o : observers_) o->end(sim_, info_);
  // After the observers: a video drawn at the end is part of the run's time.
  info_.wall_seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start_time_).count();
}

const RunInfo& StepLoop::run(const std::atomic<bool>* stop) {
  start();
  while (!over_) {
    if (stop && stop->load(std::memory_order_relaxed)) {
      info_.interrupted = true;
      break;
    }
    step();
  }
  end();
  return info_;
}

}  // namespace carry::sandbox
