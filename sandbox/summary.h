#pragma once
// The run's metrics, observed at every physics step, and summary.json.

#include <cmath>
#include <string>

#include "sandbox/json_writer.h"
#include "sandbox/simulation.h"

namespace carry::sandbox {

struct RunInfo {
  bool interrupted = false;  ///< stopped early by a signal
  bool diverged = false;     ///< stopped early: the state became non-finite
  bool welds_failed = false; ///< stopped early: a robot left its attachment point (kWeldFailure)
  double wall_seconds = 0.0;
  double stopped_at = 0.0;   ///< simulated time at the end [s]
};

/// A welded robot this far from its attachment point [m] means Box2D's solver has
/// failed (too few velocity iterations for the number of welds): the run stops.
/// Healthy runs flex by microns, 1e-5 m even through obstacle contacts.
constexpr double kWeldFailure = 0.01;

/// Why a run's state can no longer be trusted, checked after every step (carry run
/// stops, the window pauses): Diverged, a non-finite centre-of-mass velocity or payload
/// angle; WeldsFailed, a welded robot `attachment_error` metres (> kWeldFailure) from
/// its attachment point.
enum class Breakdown { None, Diverged, WeldsFailed };
Breakdown breakdown(const World& w, double attachment_error);

class SummaryRecorder {
 public:
  /// Call after every physics step.
  void observe(const Simulation& sim);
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

/// Writes text to path via a temporary file and rename, so a reader never sees half a file.
void write_file_atomically(const std::string& path, const std::string& text);

}  // namespace carry::sandbox
