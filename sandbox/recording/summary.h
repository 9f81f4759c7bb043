#pragma once
// The run's metrics, observed at every physics step, and summary.json.

#include <cmath>
#include <string>

#include "sandbox/recording/json_writer.h"
#include "sandbox/simulation/step_observer.h"

namespace carry::sandbox {

class SummaryRecorder : public StepObserver {
 public:
  void step(const Simulation& sim) override;
  /// Folds in the last state, also one that broke down (the loop's observers never see it).
  void end(const Simulation& sim, const RunInfo& info) override;
  /// All metrics, computed from the state now and what was observed.
  JsonObject to_json(const Simulation& sim, const RunInfo& info) const;

  double max_attachment_error() const { return max_attachment_error_; }
  /// The earliest time from which |‖v‖ - v_des| stayed within 5 % of v_des; < 0 if never.
  double settle_time(const Simulation& sim) const;

 private:
  double max_drift_ = 0.0;             // max |sigma_y| [m]
  double path_length_ = 0.0;           // distance travelled by the centre of mass [m]
  Eigen::Vector2d last_com_ = Eigen::Vector2d::Constant(NAN);
  double min_clearance_ = INFINITY;    // payload and robots to any obstacle [m]
  double max_route_deviation_ = 0.0;   // centre of mass from the planned polyline [m]
  double max_rotation_ = 0.0;          // max |theta - theta(0)| [rad]
  double max_attachment_error_ = 0.0;  // [m]
  double last_outside_ = 0.0;          // last time the speed was outside the 5 % band [s]
  bool ever_outside_ = false;
  bool outside_now_ = true;
};

}  // namespace carry::sandbox
