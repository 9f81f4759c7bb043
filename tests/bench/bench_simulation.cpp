// Benchmark: steps per second of the full simulation loop (controllers,
// friction, summary metrics, telemetry) against stepping the bare Box2D world
// with the same bodies and joints and nothing else.
//
//   build/tests/bench/carry_bench_simulation [seconds-per-measurement] [observers]
//
// observers: `all` (the default: the summary's per-step metrics and telemetry, as carry
// run has them), `summary` (without telemetry) or `none`. Leaving observers out changes
// nothing the simulation does, so the differences are what each costs.

#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <functional>
#include <string>

#include "sandbox/model/scenario_loader.h"
#include "sandbox/recording/summary.h"
#include "sandbox/recording/telemetry.h"
#include "sandbox/run/step_loop.h"
#include "sandbox/simulation/simulation.h"
#include "sandbox/simulation/world.h"

using namespace carry::sandbox;

namespace {

// Seconds taken by one call of run(steps).
double seconds_for(long long steps, const std::function<void(long long)>& run) {
  const auto t0 = std::chrono::steady_clock::now();
  run(steps);
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
}

enum class Observers { All, Summary, None };

void measure(const std::string& label, const Scenario& sc, double seconds, Observers observers) {
  const double dt = sc.simulation.dt;

  double final_angle = 0.0;  // of the controlled payload, at the end of the last full run
  Scenario endless = sc;  // the loop stops at the duration; the benchmark decides how many steps
  endless.simulation.duration = 1e7;
  auto full_loop = [&](long long n) {
    Simulation sim(endless);
    StepLoop loop(sim);  // with the observers of carry run's defaults
    SummaryRecorder rec;
    TelemetryCsv csv("/dev/null", sim.world().robot_count(),
                     TelemetryCsv::rows_every(sc.outputs.telemetry_interval, dt));
    if (observers != Observers::None) loop.add(rec);
    if (observers == Observers::All) loop.add(csv);
    for (long long k = 0; k < n; ++k) loop.step();
    loop.end();
    final_angle = sim.world().payload_angle();
  };
  // About `seconds` of the full loop per measurement.
  const long long steps = std::max(1000LL, static_cast<long long>(seconds / seconds_for(1000, full_loop) * 1000));

  // The bare world: the same bodies and joints, no friction (so no damping either),
  // sliding at v_des along the heading as the controlled team does, so that Box2D
  // does the same broadphase work for moving bodies in both measurements, and
  // turned to the angle the controlled payload ended the full run just timed at. The
  // angle matters: Box2D takes sin and cos of every body's angle each step, and libm
  // answers |angle| < 2^-12 rad without its polynomial, so a bare world at exactly
  // 0 rad steps about 7 % faster than the same world at paper_n6's -5.9 mrad.
  Scenario bare_sc = sc;
  bare_sc.floor.mu_f = 0.0;
  bare_sc.floor.mu_v = 0.0;
  bare_sc.payload.velocity = sc.task.v_des * Eigen::Vector2d(std::cos(sc.task.heading), std::sin(sc.task.heading));
  auto bare_loop = [&](long long n) {
    bare_sc.payload.angle = final_angle;
    World w(world_def(bare_sc));  // Step() alone: no controllers, friction or telemetry
    for (long long k = 0; k < n; ++k)
      w.box2d().Step(static_cast<float>(dt), sc.simulation.velocity_iterations,
                     sc.simulation.position_iterations);
  };

  // Interleaved, full first, best of five each, so that a slow spell of the machine hits both.
  double full_s = INFINITY, bare_s = INFINITY;
  for (int rep = 0; rep < 5; ++rep) {
    full_s = std::min(full_s, seconds_for(steps, full_loop));
    bare_s = std::min(bare_s, seconds_for(steps, bare_loop));
  }
  const double full = steps / full_s, bare = steps / bare_s;
  const double wall_for_300s = 300.0 / dt / full;
  std::printf("%-36s %6zu robots  full %10.0f steps/s  bare Box2D %10.0f steps/s  overhead %5.1f %%"
              "  300 s simulated in %.3f s wall (%.0fx real time)  [bare world at %.1f mrad]\n",
              label.c_str(), sc.robots.attach.size(), full, bare, 100.0 * (bare / full - 1.0),
              wall_for_300s, 300.0 / wall_for_300s, 1e3 * final_angle);
}

}  // namespace

int main(int argc, char** argv) {
  const double seconds = argc > 1 ? std::atof(argv[1]) : 1.0;
  const std::string which = argc > 2 ? argv[2] : "all";
  if (!(seconds > 0.0) || (which != "all" && which != "summary" && which != "none")) {
    std::fprintf(stderr, "usage: carry_bench_simulation [seconds-per-measurement > 0] [all|summary|none]\n");
    return 2;
  }
  const Observers observers = which == "all" ? Observers::All : which == "summary" ? Observers::Summary : Observers::None;
  const std::string suffix = which == "all" ? "" : which == "summary" ? " (no telemetry)" : " (no observers)";
  const std::string n6 = std::string(CARRY_SOURCE_DIR) + "/assets/scenarios/paper_n6.yaml";
  try {
    measure("paper_n6" + suffix, load_scenario(n6), seconds, observers);
    measure("paper_n6, 100 robots" + suffix,
            load_scenario(n6, {"robots={count: 100, placement: even, radius: 0.02}"}), seconds, observers);
  } catch (const std::exception& e) {
    std::fprintf(stderr, "error: %s\n", e.what());
    return 1;
  }
  return 0;
}
