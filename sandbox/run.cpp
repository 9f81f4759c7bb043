#include "sandbox/run.h"

#include <chrono>
#include <cmath>
#include <filesystem>
#include <memory>
#include <stdexcept>

#include "sandbox/simulation.h"
#include "sandbox/telemetry.h"

namespace carry::sandbox {

RunResult run_scenario(const Scenario& scenario, const RunOptions& options) {
  namespace fs = std::filesystem;
  std::error_code ec;
  fs::create_directories(options.out_dir, ec);
  if (ec) throw std::runtime_error(options.out_dir + ": cannot create the output folder: " + ec.message());

  RunResult result;
  Simulation sim(scenario);
  SummaryRecorder summary;
  std::unique_ptr<TelemetryCsv> csv;
  if (!scenario.outputs.telemetry.empty()) {
    result.telemetry_path = (fs::path(options.out_dir) / scenario.outputs.telemetry).string();
    csv = std::make_unique<TelemetryCsv>(result.telemetry_path, sim.world().robot_count());
  }
  const double dt = scenario.simulation.dt;
  const long long rows_every =
      scenario.outputs.telemetry_interval > 0
          ? std::max(1LL, std::llround(scenario.outputs.telemetry_interval / dt))
          : 1;

  const auto start = std::chrono::steady_clock::now();
  if (csv) csv->write(sim);
  while (!sim.finished()) {
    if (options.stop && options.stop->load(std::memory_order_relaxed)) {
      result.info.interrupted = true;
      break;
    }
    sim.step();
    summary.observe(sim);
    if (!sim.world().com_velocity().allFinite() || !std::isfinite(sim.world().payload_angle())) {
      result.info.diverged = true;
      break;
    }
    if (csv && sim.steps() % rows_every == 0) csv->write(sim);
  }
  csv.reset();  // closes the file: every row is complete
  result.info.stopped_at = sim.world().time();
  result.info.wall_seconds =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();

  result.summary_json = summary.to_json(sim, result.info).dump() + "\n";
  if (!scenario.outputs.summary.empty()) {
    result.summary_path = (fs::path(options.out_dir) / scenario.outputs.summary).string();
    write_file_atomically(result.summary_path, result.summary_json);
  }
  return result;
}

}  // namespace carry::sandbox
