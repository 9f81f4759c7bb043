#pragma once
// An experiment as a file: a base scenario, axes over the key paths that --set
// accepts, seeds, the metrics to collect and a success rule. A sweep expands into
// points, each a resolved scenario with its own run directory.
//
//   base: ../scenarios/paper_n6.yaml    # relative to the sweep file
//   set: {simulation.duration: 100}     # applied to every point
//   variants: {law: {firas: {avoidance.law: firas}, gap: {...}}, family: {dense: {base: F}}}
//                                       # named axes: a label stands for its overrides
//   grid: {robots.count: [2, 4, 8]}     # cartesian product of its keys
//   zip: {controller.k: [0.1, 0.2], controller.k_i: [0.005, 0.01]}  # parallel lists
//   random: {samples: 20, seed: 7, ranges: {controller.k: [0.1, 0.5]}}  # uniform samples
//   seeds: 10                           # or a list; sets simulation.seed
//   metrics: [final_drift, total_rotation_deg]   # summary fields; default every scalar
//   success: ["goal.reached == true", "obstacles.contacts == 0"]  # all must hold
//   outputs: {telemetry: false, video: false, figures: false}
//   table: {counts: {contact: "obstacles.contacts > 0"}, medians: [goal.time]}
//
// Errors name the sweep file's line, column and key (exit 2 in the CLI).

#include <cstdint>
#include <string>
#include <utility>
#include <vector>

#include "sandbox/model/scenario.h"

namespace carry::sandbox {

/// One condition of the success rule: a summary field compared with a value.
struct Condition {
  std::string field;  ///< a summary field, dotted ("obstacles.contacts")
  std::string op;     ///< ==, !=, <, <=, >, >=
  std::string value;  ///< a number, true, false or null
  std::string text;   ///< as written
};

/// The sweep's table (DIR/table.csv and table.md): one row per cell, its runs and success
/// rate with the Wilson interval, then how many runs meet each count's condition, then
/// the median of each field.
struct TableDef {
  bool present = false;
  std::vector<std::pair<std::string, Condition>> counts;  ///< (column name, condition)
  std::vector<std::string> medians;                        ///< summary fields
};

struct SweepDef {
  std::string file;                  ///< the sweep file
  std::string base;                  ///< the base scenario, resolved against the file's folder
  std::vector<std::string> set;      ///< "key=value" applied to every point
  std::vector<std::string> axes;     ///< the key paths that vary, in file order (seed last when seeded)
  std::vector<std::string> metrics;  ///< empty: every scalar of the summary
  std::vector<Condition> success;    ///< empty: a run succeeds when it completed
  TableDef table;
  bool telemetry = false, video = false, figures = false;
};

struct SweepPoint {
  int id = 0;                                              ///< 0-based, in expansion order
  std::vector<std::pair<std::string, std::string>> values; ///< (key path, YAML value) per axis
  Scenario scenario;                                       ///< resolved: base + set + values
  std::string scenario_yaml;                               ///< scenario_yaml(scenario): runnable by carry run
  std::string hash;                                        ///< of scenario_yaml, 16 hex digits
};

struct Sweep {
  SweepDef def;
  std::vector<SweepPoint> points;
};

/// Reads, validates and expands a sweep file; every point's scenario is loaded, so a
/// bad key path or value is reported here with the sweep file's location. Throws InputError.
Sweep load_sweep(const std::string& path);

/// The summary's field names a metric or a condition may use (dotted, scalars only).
std::vector<std::string> summary_fields();

/// FNV-1a 64 of text, as 16 hex digits.
std::string text_hash(const std::string& text);

}  // namespace carry::sandbox
