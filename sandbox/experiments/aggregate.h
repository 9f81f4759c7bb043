#pragma once
// Aggregation of a sweep directory, a separate and idempotent step over the run
// directories (so local, parallel and sharded runs merge the same way):
//
//   results.csv    one row per complete run: run, each axis value, each metric, success
//   aggregate.csv  per cell of the axes (every axis but the seed) and metric: count, mean,
//                  standard deviation, median, min, max, a 95 % interval of the mean
//                  (Student's t), and the cell's success rate with its Wilson interval
//   table.csv/.md  when the sweep file asks for a table: one row per cell, its success
//                  rate with the Wilson interval, counts of runs meeting conditions, medians
//   missing.csv    only while some point has no complete run: run, folder, state (why:
//                  not started, unfinished, interrupted, ...) and its axis values
//
// Values are written as summary.json has them, so the files are byte-identical
// whichever way the runs were made.

#include <functional>
#include <string>
#include <vector>

namespace carry::sandbox {

class Drawing;  // run/drawing.h

struct MissingRun {
  int id = 0;
  std::string state;  ///< as run_state() says it
};

struct AggregateReport {
  int points = 0, complete = 0;
  std::vector<MissingRun> missing;  ///< the points without a complete run, in point order
  std::string results_path, aggregate_path, missing_path;
  std::vector<std::string> plots;  ///< PNG and SVG files under DIR/plots
  std::vector<std::string> table_paths;  ///< DIR/table.csv and table.md, when the sweep has a table
};

/// Reads DIR/sweep.json and DIR/runs/; writes DIR/results.csv and DIR/aggregate.csv, and
/// with a drawing the plots into DIR/plots. Throws std::runtime_error when DIR holds no sweep.
AggregateReport aggregate_sweep(const std::string& dir, const Drawing* drawing = nullptr);
/// The same, asking for the drawing only when there are plots to draw: loading carry's drawing
/// module takes a good part of a second, which a sweep without axes need not pay.
AggregateReport aggregate_sweep(const std::string& dir, const std::function<const Drawing*()>& drawing);

/// The Wilson score interval of k successes in n trials at 95 % (z = 1.96).
void wilson_interval(int k, int n, double& lo, double& hi);
/// Student's t quantile for a two-sided 95 % interval with df degrees of freedom.
double t_quantile_95(int df);

}  // namespace carry::sandbox
