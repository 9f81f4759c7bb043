#include "sandbox/experiments/sweep_table.h"

#include <cmath>
#include <cstdio>
#include <filesystem>
#include <sstream>
#include <utility>

#include "sandbox/model/atomic_file.h"

namespace carry::sandbox {

namespace fs = std::filesystem;

std::string csv_field(const std::string& s) {
  if (s.find_first_of(",\"\n") == std::string::npos) return s;
  std::string q = "\"";
  for (char c : s) q += c == '"' ? std::string("\"\"") : std::string(1, c);
  return q + "\"";
}

std::string table_number(double x) {
  if (!std::isfinite(x)) return "";
  char buf[32];
  std::snprintf(buf, sizeof buf, "%.10g", x);
  return buf;
}

namespace {

const auto& csv = csv_field;
const auto& number = table_number;

// For reading: three significant digits, a dash when undefined.
std::string short_number(double x) {
  if (!std::isfinite(x)) return "–";
  char buf[32];
  std::snprintf(buf, sizeof buf, "%.3g", x);
  return buf;
}

std::string percent(double x) {
  char buf[16];
  std::snprintf(buf, sizeof buf, "%.0f", 100.0 * x);
  return buf;
}

}  // namespace

std::string metric_with_unit(const std::string& metric) {
  static const std::vector<std::pair<std::string, std::string>> units = {
      {"final_drift", "m"}, {"max_drift", "m"}, {"final_sigma_x", "m"}, {"path_length", "m"},
      {"obstacles.min_clearance", "m"}, {"route.max_deviation", "m"}, {"route.final_deviation", "m"},
      {"prediction.error_norm", "m"}, {"prediction.simulated_error_norm", "m"}, {"max_attachment_error", "m"},
      {"total_rotation", "rad"}, {"max_rotation", "rad"}, {"total_rotation_deg", "deg"},
      {"prediction.theta_ss_deg", "deg"}, {"prediction.simulated_theta_deg", "deg"},
      {"final_speed", "m/s"}, {"final_speed_error", "m/s"}, {"final_velocity_error", "m/s"}, {"final_v_des", "m/s"},
      {"final_angular_velocity", "rad/s"}, {"time_within_5pct", "s"}, {"goal.time", "s"}, {"stalled_since", "s"},
      {"simulated_time", "s"}, {"wall_seconds", "s"}, {"obstacles.contact_impulse", "N s"},
      {"estimates.coulomb_sum_norm", "N"}, {"estimates.viscous_sum", "N s/m"}};
  for (const auto& [name, unit] : units)
    if (name == metric) return metric + " [" + unit + "]";
  return metric;
}

std::vector<std::string> write_sweep_table(const SweepTable& t, const std::string& dir) {
  std::ostringstream c, m;
  for (const auto& a : t.axes) c << csv(a) << ",";
  c << "runs,successes,success_rate,wilson_lo,wilson_hi";
  for (const auto& n : t.count_names) c << "," << csv(n);
  for (const auto& f : t.median_fields) c << "," << csv("median " + f);
  c << "\n";

  m << "|";
  for (const auto& a : t.axes) m << " " << a << " |";
  m << " runs | success [95 % Wilson] |";
  for (std::size_t k = 0; k < t.count_names.size(); ++k) m << " " << t.count_names[k] << " |";
  for (const auto& f : t.median_fields) m << " median " << metric_with_unit(f) << " |";
  m << "\n|";
  for (std::size_t k = 0; k < t.axes.size(); ++k) m << " --- |";
  m << " ---: | ---: |";
  for (std::size_t k = 0; k < t.count_names.size() + t.median_fields.size(); ++k) m << " ---: |";
  m << "\n";

  for (const auto& r : t.rows) {
    const double rate = r.runs > 0 ? static_cast<double>(r.successes) / r.runs : NAN;
    for (const auto& v : r.cell) c << csv(v) << ",";
    c << r.runs << "," << r.successes << "," << number(rate) << "," << number(r.wilson_lo) << ","
      << number(r.wilson_hi);
    for (int n : r.counts) c << "," << n;
    for (double x : r.medians) c << "," << number(x);
    c << "\n";

    m << "|";
    for (const auto& v : r.cell) m << " " << v << " |";
    m << " " << r.runs << " | " << percent(rate) << " % [" << percent(r.wilson_lo) << ", " << percent(r.wilson_hi)
      << "] |";
    for (int n : r.counts) m << " " << n << " |";
    for (double x : r.medians) m << " " << short_number(x) << " |";
    m << "\n";
  }
  if (!t.count_names.empty()) {
    m << "\nCounted: ";
    for (std::size_t k = 0; k < t.count_names.size(); ++k)
      m << (k ? "; " : "") << t.count_names[k] << ": `" << t.count_conditions[k] << "`";
    m << ". Medians over the runs that have the field.\n";
  }
  const std::string csv_path = (fs::path(dir) / "table.csv").string(), md_path = (fs::path(dir) / "table.md").string();
  write_file_atomically(csv_path, c.str());
  write_file_atomically(md_path, m.str());
  return {csv_path, md_path};
}

}  // namespace carry::sandbox
