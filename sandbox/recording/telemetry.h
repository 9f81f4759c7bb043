#pragma once
// telemetry.csv: one row per telemetry interval. Columns, SI units:
//   t; payload x, y (system centre of mass), theta (payload angle), vx, vy, omega;
//   sigma_x, sigma_y, s_x, s_y (eq. 6, task frame); then for each robot i (1-based):
//   ri_ux, ri_uy (force), ri_m, ri_afx, ri_afy, ri_av (its estimates Theta_i^).
// Rows are buffered and written whole (never half a row), at least every 64 KiB
// and on close, so an interrupted or killed run leaves a valid file. A failed write
// (a full disk) is cut back to the last whole row and reported by error(); the run
// goes on and says at its end what was lost.

#include <string>
#include <vector>

#include "sandbox/simulation/step_observer.h"

namespace carry::sandbox {

/// The CSV's column names for a team of `robots`: t, x, ..., s_y, then r1_ux ... rN_av.
std::vector<std::string> telemetry_columns(int robots);
/// One row's values in telemetry_columns() order, in full precision (the CSV writes each
/// as the shortest text of its float); `out` is resized.
void telemetry_values(const Simulation& sim, std::vector<double>& out);

class TelemetryCsv : public StepObserver {
 public:
  /// Opens `path` and writes the header; as an observer it writes a row at the start and
  /// every `rows_every` steps after. Throws std::runtime_error when the header cannot be written.
  TelemetryCsv(const std::string& path, int robots, long long rows_every = 1);
  ~TelemetryCsv() override;
  TelemetryCsv(const TelemetryCsv&) = delete;
  TelemetryCsv& operator=(const TelemetryCsv&) = delete;

  void write(const Simulation& sim);
  void start(const Simulation& sim) override { write(sim); }
  void step(const Simulation& sim) override {
    if (++since_row_ < rows_every_) return;
    since_row_ = 0;
    write(sim);
  }
  /// Closes the file: every row is complete.
  void end(const Simulation&, const RunInfo&) override { close(); }

  /// Why rows were lost ("<path>: cannot write telemetry: <reason>, ..."); empty when none were.
  const std::string& error() const { return error_; }

  /// The steps between rows for an interval of simulated seconds (0: every step).
  static long long rows_every(double interval, double dt);

 private:
  void flush();
  void close();

  int fd_ = -1;
  std::string path_;
  std::string error_;
  long long bytes_ = 0, rows_ = 0;  // written whole so far
  long long rows_every_ = 1, since_row_ = 0;

  std::vector<double> values_;  // reused each row
  std::string pending_;  // whole rows not yet written
  long long pending_rows_ = 0;
};

}  // namespace carry::sandbox
