# Local avoidance on seeded clutter: the repulsive term's gain against its influence
# distance, ten seeded courses (the clutter generator's seed is the run's) per cell;
# success = goal reached with no contact. The heat map is plots/success_*.png.
#   carry sweep assets/sweeps/avoidance_clutter.yaml --out out/avoidance_clutter
base: ../courses/clutter.yaml
grid:
  avoidance.firas.gain: [0.5, 1.0, 2.0]
  avoidance.firas.influence: [1.0, 1.5, 2.0]
seeds: 10
metrics: [obstacles.contacts, obstacles.min_clearance, goal.time, max_drift, max_rotation]
success: ["goal.reached == true", "obstacles.contacts == 0"]
