# Issue 26's compass benchmark, as its file was at 3dee5b1^ (assets/sweeps/avoidance_compass.yaml
# then: the gap law with each robot's compass, 12 and 25 obstacles, a 72-ray ring over 4 m and a
# 144-ray ring over 8 m, seeds 2001-2100), with the sensor set back to that time's ideal one: no
# range noise, no occlusion, a scan at every control tick, an exact compass, the grasp known
# exactly. Not a result of the project (docs/obstacles.md has those) but the sweep whose wall time
# the issue asked to cut, run by tests/bench/bench_compass.sh.
base: ../../assets/courses/clutter.yaml
set:
  avoidance.law: gap
  avoidance.gap.lookahead: 4.5
  sensing.rate: 0
  sensing.noise: 0
  sensing.occlusion: false
  sensing.heading.noise_deg: 0
  sensing.heading.bias_deg: 0
  sensing.heading.drift_deg: 0
  avoidance.grasp_error: 0
grid:
  course.generators.0.count: [12, 25]
zip:
  sensing.range: [4.0, 8.0]
  sensing.rays: [72, 144]
  avoidance.gap.heading_hold: [0.6, 0.3]
seeds: {from: 2001, count: 100}
metrics: [obstacles.contacts, obstacles.min_clearance, goal.time, max_drift, max_rotation]
success: ["goal.reached == true", "obstacles.contacts == 0"]
