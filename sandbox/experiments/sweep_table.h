#pragma once
// A sweep's table, one row per cell (experiments.md, "Tables"): DIR/table.csv for tools
// and DIR/table.md to paste into a document. Private to the experiments layer; the
// numbers come from aggregate.cpp.

#include <string>
#include <vector>

namespace carry::sandbox {

struct SweepTableRow {
  std::vector<std::string> cell;  ///< the cell's value on each axis
  int runs = 0, successes = 0;
  double wilson_lo = 0.0, wilson_hi = 0.0;
  std::vector<int> counts;        ///< per count column: the runs meeting its condition
  std::vector<double> medians;    ///< per median column; NaN when no run has the field
};

struct SweepTable {
  std::vector<std::string> axes;
  std::vector<std::string> count_names, count_conditions;
  std::vector<std::string> median_fields;
  std::vector<SweepTableRow> rows;
};

/// Writes DIR/table.csv and DIR/table.md (each atomically); returns their paths.
std::vector<std::string> write_sweep_table(const SweepTable& table, const std::string& dir);

/// A field as RFC 4180 quotes it (only when it holds a comma, a quote or a newline).
std::string csv_field(const std::string& s);
/// A number as the tables write it: 10 significant digits, empty when not finite.
std::string table_number(double x);

/// A summary field with its unit, "goal.time [s]" (summary.h); the field alone without one.
std::string metric_with_unit(const std::string& metric);

}  // namespace carry::sandbox
