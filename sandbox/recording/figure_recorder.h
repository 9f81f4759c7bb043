#pragma once
// The samples and snapshots of the paper-style figures (video/figures.h), as a step observer.

#include "sandbox/simulation/step_observer.h"
#include "video/figure_data.h"

namespace carry::sandbox {

/// Collects the samples and snapshots of the paper-style figures during a run.
class FigureRecorder : public StepObserver {
 public:
  /// samples: about how many time samples; snapshots: how many payload snapshots.
  FigureRecorder(const Scenario& scenario, int samples = 1500, int snapshots = 8);
  void start(const Simulation& sim) override { observe(sim); }
  void step(const Simulation& sim) override { observe(sim); }
  const video::FigureData& data() const { return data_; }

 private:
  void observe(const Simulation& sim);

  video::FigureData data_;
  long long sample_every_ = 1, total_steps_ = 1;
  int snapshots_ = 2, next_snapshot_ = 0;  // snapshot j at step round(j * total / (snapshots - 1))
};

}  // namespace carry::sandbox
