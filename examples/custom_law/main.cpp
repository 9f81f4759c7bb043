// Runs a scenario file with the law registered in leaky_pi_law.cpp, writing
// telemetry.csv and summary.json as `carry run` does.
//   custom_law scenario.yaml out_dir
#include <cstdio>
#include <exception>

#include "sandbox/model/scenario_loader.h"
#include "sandbox/run/run.h"

int main(int argc, char** argv) {
  if (argc < 3) {
    std::fprintf(stderr, "usage: custom_law scenario.yaml out_dir\n");
    return 2;
  }
  try {
    const carry::sandbox::Scenario sc = carry::sandbox::load_scenario(argv[1]);  // controller.kind: leaky_pi
    carry::sandbox::RunOptions options;
    options.out_dir = argv[2];
    const carry::sandbox::RunResult r = carry::sandbox::run_scenario(sc, options);
    std::printf("%s", r.summary_json.c_str());
    return r.info.diverged ? 1 : 0;
  } catch (const std::exception& e) {
    std::fprintf(stderr, "error: %s\n", e.what());
    return 2;
  }
}
