// Benchmark: the cost of one robot's range sensing (one ring of rays).
// 1. One scan as the avoidance benchmark's robots take it: 72 rays over 4 m and 144 over
//    8 m, in the sparse and the dense clutter of assets/courses (12 and 25 obstacles over
//    18 m x 8 m), with the team's occlusion and without.
// 2. With 10 and with 10,000 obstacles in the world. The obstacles are spread at the same
//    density around the team in both worlds, so what grows is only the world, not the
//    neighbourhood: a ratio near 1 shows the broadphase does the work.
//
//   build/tests/bench/carry_bench_sensing

#include <chrono>
#include <cmath>
#include <cstdio>

#include "obstacles/generators.h"
#include "obstacles/range_sensor.h"
#include "sandbox/model/scenario_loader.h"
#include "sandbox/simulation/world.h"

using namespace carry;

namespace {

// spread: the obstacles fill a square at 0.1 per square metre around the team.
// Otherwise: the same 10 obstacles around the team in every world, the rest far away.
double ns_per_sense(int obstacles, int rays, double range, bool spread) {
  sandbox::Scenario sc = sandbox::load_scenario(std::string(CARRY_SOURCE_DIR) + "/assets/scenarios/paper_n6.yaml");
  obstacles::ClutterDef near;
  near.count = spread ? obstacles : 10;
  const double half = 0.5 * std::sqrt(near.count / 0.1);
  near.region_min = {-half, -half};
  near.region_max = {half, half};
  near.keep_out = {{{0, 0}, 2.0}};
  sc.course.obstacles = obstacles::random_clutter(near, 42);
  if (!spread && obstacles > 10) {
    obstacles::ClutterDef far = near;
    far.count = obstacles - 10;
    far.region_min = {50.0, -500.0};
    far.region_max = {1050.0, 500.0};
    far.keep_out.clear();
    const auto more = obstacles::random_clutter(far, 43);
    sc.course.obstacles.insert(sc.course.obstacles.end(), more.begin(), more.end());
  }
  sc.sensing.enabled = true;
  sc.sensing.sensor = {rays, range, 0.0};
  sc.sensing.sensor.occlusion = false;  // as measured in docs/performance.md: rays through the team
  sandbox::World w(sandbox::world_def(sc));
  obstacles::RangeSensor sensor(sc.sensing.sensor, 1);
  std::vector<obstacles::RangeRay> out;
  const int reps = 20000;
  double best = 1e18;
  for (int trial = 0; trial < 3; ++trial) {
    const auto t0 = std::chrono::steady_clock::now();
    for (int k = 0; k < reps; ++k) sensor.sense(w.box2d(), w.robot_position(k % w.robot_count()), out);
    best = std::min(best, std::chrono::duration<double, std::nano>(std::chrono::steady_clock::now() - t0).count() / reps);
  }
  return best;
}

// The team of paper_n6 in the middle of an 18 m x 8 m band of `count` obstacles, as in
// clutter.yaml (sizes 0.3-0.6 m) but all around it; each robot scans in turn from its ring's
// mount, 1 cm outward of its centre as sandbox/simulation/sensors/range_scan.cpp places it.
double ns_per_scan(int count, int rays, double range, bool occlusion) {
  sandbox::Scenario sc = sandbox::load_scenario(std::string(CARRY_SOURCE_DIR) + "/assets/scenarios/paper_n6.yaml");
  obstacles::ClutterDef band;
  band.count = count;
  band.region_min = {-9.0, -4.0};
  band.region_max = {9.0, 4.0};
  band.size_min = 0.3;
  band.size_max = 0.6;
  band.keep_out = {{{0, 0}, 1.6}};
  sc.course.obstacles = obstacles::random_clutter(band, 7);
  sc.sensing.enabled = true;
  sc.sensing.sensor = {rays, range, 0.0};
  sc.sensing.sensor.occlusion = occlusion;
  sandbox::World w(sandbox::world_def(sc));
  obstacles::RangeSensor sensor(sc.sensing.sensor, 1);
  std::vector<obstacles::RangeRay> out;
  std::vector<Eigen::Vector2d> mounts;
  for (int i = 0; i < w.robot_count(); ++i) {
    const Eigen::Vector2d at = w.robot_position(i), outward = (at - w.payload_position()).normalized();
    mounts.push_back(occlusion ? Eigen::Vector2d(at + 0.01 * outward) : at);
  }
  const int reps = 20000;
  double best = 1e18;
  for (int trial = 0; trial < 3; ++trial) {
    const auto t0 = std::chrono::steady_clock::now();
    for (int k = 0; k < reps; ++k) {
      const int i = k % w.robot_count();
      sensor.sense(w.box2d(), mounts[i], out, 0.0, w.robot_fixture(i));
    }
    best = std::min(best, std::chrono::duration<double, std::nano>(std::chrono::steady_clock::now() - t0).count() / reps);
  }
  return best;
}

}  // namespace

int main() {
  std::printf("ns per scan of one robot of paper_n6's team, best of 3 x 20,000\n");
  for (const auto& [rays, range] : {std::pair{72, 4.0}, std::pair{144, 8.0}})
    for (int count : {12, 25})
      for (bool occlusion : {true, false})
        std::printf("%3d rays, %.0f m, %2d obstacles (%s), %-12s %8.0f\n", rays, range, count,
                    count == 12 ? "sparse" : "dense", occlusion ? "occluded:" : "not occluded:",
                    ns_per_scan(count, rays, range, occlusion));
  std::printf("\nns per robot per sensing step (one ring of rays), best of 3 x 20,000\n");
  for (bool spread : {false, true})
    for (double range : {2.0, 5.0}) {
      const int rays = 24;
      const double few = ns_per_sense(10, rays, range, spread), many = ns_per_sense(10000, rays, range, spread);
      std::printf("%-44s %2d rays, %.0f m: 10 obstacles %6.0f, 10,000 obstacles %6.0f: ratio %.2f\n",
                  spread ? "same density, world 1000x larger" : "same 10 nearby, 9,990 more far away", rays, range,
                  few, many, many / few);
    }
  return 0;
}
