// Embedding carry: build a scenario in code (or load one with load_scenario), step
// it through the one loop with an observer of your own, print the drift. Needs carry's
// core component alone (no OpenCV): #include <carry/carry.h>, link carry::core.
//   embed [scenario.yaml]
#include <carry/carry.h>

#include <cmath>
#include <cstdio>

using namespace carry::sandbox;

// Watches the run: the largest drift from the desired line, sigma_y of eq. (6).
struct MaxDrift : StepObserver {
  double worst = 0.0;
  void step(const Simulation& sim) override { worst = std::fmax(worst, std::fabs(sim.tracking().sigma.y())); }
};

int main(int argc, char** argv) {
  Scenario sc = argc > 1 ? load_scenario(argv[1]) : Scenario{};  // Scenario{}: the paper's N = 6 setup
  sc.simulation.duration = 60.0;
  Simulation sim(sc);
  StepLoop loop(sim);
  MaxDrift drift;
  loop.add(drift);
  loop.run();
  const SimulationState state = sim.state();
  const double speed = state.com_velocity.norm();
  std::printf("t = %.1f s: speed %.4f m/s (v_des %.2f), drift %.2e m, largest %.2e m\n", state.time, speed,
              sc.task.v_des, sim.tracking().sigma.y(), drift.worst);
  return std::fabs(speed - sc.task.v_des) < 0.05 * sc.task.v_des ? 0 : 1;  // the example checks itself
}
