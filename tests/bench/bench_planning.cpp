// Benchmark: planning time and path length on a 100-obstacle map for each
// planner offered, against the best path RRT* finds in 30 s.
//
//   build/tests/bench/carry_bench_planning [seconds-per-planner (5)] [reference-seconds (30)]
//
// Anytime planners (RRT*, Informed RRT*, PRM*, LazyPRM*, FMT) use their whole
// budget; the others stop at their first solution. Every path is simplified the
// same way. One process: OMPL's seed applies once, so reruns differ slightly.

#include <cstdio>
#include <cstdlib>

#include "obstacles/generators.h"
#include "planning/planner.h"
#include "sandbox/run/route.h"
#include "sandbox/model/scenario_loader.h"

using namespace carry;

int main(int argc, char** argv) {
  const double budget = argc > 1 ? std::atof(argv[1]) : 5.0;
  const double reference_budget = argc > 2 ? std::atof(argv[2]) : 30.0;
  try {
    sandbox::Scenario sc = sandbox::load_scenario(std::string(CARRY_SOURCE_DIR) + "/assets/scenarios/paper_n6.yaml",
                                                  {"task.goal={position: [40.0, 0.0], tolerance: 0.5}", "planner={}"});
    obstacles::ClutterDef d;
    d.count = 100;
    d.region_min = {3.0, -10.0};
    d.region_max = {37.0, 10.0};
    d.size_min = 0.3;
    d.size_max = 1.0;
    d.keep_out = {{{0, 0}, 2.5}, {{40, 0}, 2.5}};
    sc.course.obstacles = obstacles::random_clutter(d, 11);
    sc.planner.clearance = 0.2;
    planning::PlanningProblem p = sandbox::planning_problem(sc);
    p.config.explicit_bounds = true;
    p.config.bounds_min = {-4.0, -12.0};
    p.config.bounds_max = {44.0, 12.0};

    p.config.planner = "rrtstar";
    p.config.time_limit = reference_budget;
    const planning::Plan best = planning::plan(p);
    std::printf("100 obstacles, footprint of paper_n6 + 0.2 m, straight distance 40 m\n");
    std::printf("reference: rrtstar for %.0f s: %.2f m\n\n", reference_budget, best.length);
    std::printf("%-16s %10s %10s %12s %8s\n", "planner", "time [s]", "length [m]", "vs reference", "vertices");
    for (const auto& name : planning::planner_names()) {
      p.config.planner = name;
      p.config.time_limit = budget;
      try {
        const planning::Plan plan = planning::plan(p);
        std::printf("%-16s %10.3f %10.2f %11.1f%% %8zu\n", name.c_str(), plan.seconds, plan.length,
                    100.0 * (plan.length / best.length - 1.0), plan.polyline.size());
      } catch (const planning::PlanningError& e) {
        std::printf("%-16s failed: %s\n", name.c_str(), e.what());
      }
    }
  } catch (const std::exception& e) {
    std::fprintf(stderr, "error: %s\n", e.what());
    return 1;
  }
  return 0;
}
