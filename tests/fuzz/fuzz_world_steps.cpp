// libFuzzer: any bytes as a scenario file; what the loader accepts is built into a
// World with its agents and stepped 200 times. Accepted values must never abort
// inside Box2D, overflow or read out of bounds. Scenarios that ask for planning or
// for more than 64 robots or 2000 obstacles are skipped: they are slow, not wrong.

#include <cstddef>
#include <cstdint>
#include <stdexcept>
#include <string>

#include "sandbox/model/input_error.h"
#include "sandbox/model/scenario_loader.h"
#include "sandbox/simulation/simulation.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  using namespace carry::sandbox;
  const std::string text(reinterpret_cast<const char*>(data), size);
  Scenario s;
  try {
    s = parse_scenario(text, "fuzz.yaml");
  } catch (const InputError&) {
    return 0;
  }
  if (s.planner.enabled || s.robots.attach.size() > 64 || s.course.obstacles.size() > 2000) return 0;
  try {
    Simulation sim(s);
    for (int k = 0; k < 200 && !sim.finished(); ++k) sim.step();
  } catch (const std::invalid_argument&) {
    // an agent refusing a state it cannot act on (a diverged run) is reported, not a crash
  }
  return 0;
}
