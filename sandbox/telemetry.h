#pragma once
// telemetry.csv: one row per telemetry interval. Columns, SI units:
//   t; payload x, y (system centre of mass), theta (payload angle), vx, vy, omega;
//   sigma_x, sigma_y, s_x, s_y (eq. 6, task frame); then for each robot i (1-based):
//   ri_ux, ri_uy (force), ri_m, ri_afx, ri_afy, ri_av (its estimates Theta_i^).
// Rows are buffered and written whole (never half a row), at least every 64 KiB
// and on close, so an interrupted or killed run leaves a valid file.

#include <cstdio>
#include <string>

#include "sandbox/simulation.h"

namespace carry::sandbox {

class TelemetryCsv {
 public:
  /// Opens `path` and writes the header. Throws std::runtime_error on failure.
  TelemetryCsv(const std::string& path, int robots);
  ~TelemetryCsv();
  TelemetryCsv(const TelemetryCsv&) = delete;
  TelemetryCsv& operator=(const TelemetryCsv&) = delete;

  void write(const Simulation& sim);

 private:
  std::FILE* file_ = nullptr;
  std::string path_;
  void flush();

  std::string row_;
  std::string pending_;  // whole rows not yet written
};

}  // namespace carry::sandbox
