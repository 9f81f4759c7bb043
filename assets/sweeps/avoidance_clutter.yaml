# Local avoidance on seeded clutter: the repulsive term's gain against its influence
# distance, ten seeded courses (the clutter generator's seed is the run's) per cell;
# success = goal reached with no contact. The heat map is plots/success_*.png.
#   carry sweep assets/sweeps/avoidance_clutter.yaml --out out/avoidance_clutter
# The sensor and law of the first clutter course, stated here so that the course file may
# change: FIRAS with a 24-ray, 2 m ring read at every tick through the team, exact.
base: ../courses/clutter.yaml
set:
  avoidance: {enabled: true, law: firas, windup: freeze, grasp_error: 0.0}
  sensing: {rays: 24, range: 2.0, noise: 0.0, rate: 0, occlusion: false,
            heading: {enabled: true, noise_deg: 0.0, bias_deg: 0.0, drift_deg: 0.0}}
grid:
  avoidance.firas.gain: [0.5, 1.0, 2.0]
  avoidance.firas.influence: [1.0, 1.5, 2.0]
seeds: 10
metrics: [obstacles.contacts, obstacles.min_clearance, goal.time, max_drift, max_rotation]
success: ["goal.reached == true", "obstacles.contacts == 0"]
