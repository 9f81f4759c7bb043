// Benchmark: a rigid team (simulation.attachment: rigid) against its size, N = 100 to
// 10,000 robots, 10 s simulated of paper_n6 with N robots evenly placed; the payload is
// paper_n6's scaled up (sides, and mass and inertia with them, as a plate of the same
// density) once N robots at 5 cm spacing would not fit round its 5.79 m perimeter. Prints
// the time to build the world, the real-time factor of the steps and their wall time per
// robot per step, which stays flat when the cost grows as N. The target of issue 26 (N = 1000 at 100x, N = 10,000 at 10x) is a
// cost of 20 ns per robot per step at 2 ms steps.
//
//   build/tests/bench/carry_bench_team_size [simulated-seconds]

#include <algorithm>
#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <string>

#include "sandbox/model/scenario_loader.h"
#include "sandbox/run/step_loop.h"
#include "sandbox/simulation/simulation.h"

using namespace carry::sandbox;

int main(int argc, char** argv) {
  const double seconds = argc > 1 ? std::atof(argv[1]) : 10.0;
  const std::string n6 = std::string(CARRY_SOURCE_DIR) + "/assets/scenarios/paper_n6.yaml";
  std::printf("%6s %14s %10s %10s %12s %18s\n", "robots", "payload [m]", "build [s]", "run [s]", "x real time",
              "ns per robot-step");
  try {
    for (int n : {100, 250, 500, 1000, 2000, 5000, 10000}) {
      const double scale = std::max(1.0, 0.05 * n / 5.789);  // perimeter 2 (2 + 0.8944) m
      char size[160];
      std::snprintf(size, sizeof size, "payload={size: [%g, %g], mass: %g, inertia: %g}", 2.0 * scale,
                    0.8944 * scale, scale * scale, 0.4 * scale * scale * scale * scale);
      Scenario sc = load_scenario(n6, {"robots={count: " + std::to_string(n) + ", placement: even, radius: 0.02}",
                                       "simulation.attachment=rigid", size,
                                       "simulation.duration=" + std::to_string(seconds)});
      const auto t_build = std::chrono::steady_clock::now();
      Simulation sim(sc);
      StepLoop loop(sim);
      const auto t0 = std::chrono::steady_clock::now();
      const double build = std::chrono::duration<double>(t0 - t_build).count();
      while (!sim.finished()) loop.step();
      loop.end();
      const double wall = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
      const double steps = seconds / sc.simulation.dt;
      std::printf("%6d %6.1f x %5.1f %10.3f %10.3f %12.1f %18.1f\n", n, 2.0 * scale, 0.8944 * scale, build, wall,
                  seconds / wall, 1e9 * wall / (steps * n));
    }
  } catch (const std::exception& e) {
    std::fprintf(stderr, "error: %s\n", e.what());
    return 1;
  }
  return 0;
}
