# Local avoidance benchmark, dense family: the three laws on seeded clutter (25 obstacles
# over the shipped region), with the shipped sensor (24 rays, 2 m) and a denser,
# longer one (72 rays, 4 m). Success = goal reached with no contact within the
# 400 s duration (the obstacle-free run takes 245 s: well inside twice that).
# Seeds 1001-1100 were never run while the laws were tuned (tuning used 1-40).
#   carry sweep assets/sweeps/avoidance_dense.yaml --out out/avoidance_dense
base: ../courses/clutter.yaml
set:
  course.generators.0.count: 25
grid:
  avoidance.law: [firas, vortex, gap]
zip:
  sensing.range: [2.0, 4.0]
  sensing.rays: [24, 72]
seeds: {from: 1001, count: 100}
metrics: [obstacles.contacts, obstacles.min_clearance, goal.time, max_drift, max_rotation]
success: ["goal.reached == true", "obstacles.contacts == 0"]
