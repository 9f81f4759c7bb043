# Local avoidance benchmark: the three registered laws on seeded clutter (12 obstacles
# over the shipped region), with the shipped sensor (24 rays, 2 m) and a denser,
# longer one (72 rays, 4 m). Success = goal reached with no contact within the
# 400 s duration (the obstacle-free run takes 245 s: well inside twice that).
# Seeds 1001-1100 were never run while the laws were tuned (tuning used 1-40).
#   carry sweep assets/sweeps/avoidance_laws.yaml --out out/avoidance_laws
base: ../courses/clutter.yaml
grid:
  avoidance.law: [firas, vortex, gap]
zip:
  sensing.range: [2.0, 4.0]
  sensing.rays: [24, 72]
seeds: {from: 1001, count: 100}
metrics: [obstacles.contacts, obstacles.min_clearance, goal.time, max_drift, max_rotation]
success: ["goal.reached == true", "obstacles.contacts == 0"]
