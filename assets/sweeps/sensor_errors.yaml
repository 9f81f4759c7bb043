# A real sensor's errors one at a time, then together: the gap law with each robot's compass
# (heading_hold 0.6, lookahead 4.5 as tuned on clutter seeds 1-40) on the dense family
# (25 obstacles), 72 rays over 4 m. Rows: ideal; range noise 1 cm; 20 Hz scans; compass
# noise 1 deg; compass bias spread 2 deg; grasp error 5 %; all of them with a compass drift
# of 0.1 deg/sqrt(s) (the "realistic" sensor of docs/obstacles.md, occlusion off); the same
# with occlusion. Seeds 3001-3006 were never used for tuning. A first look (6 seeds per
# row), not the benchmark:
#   carry sweep assets/sweeps/sensor_errors.yaml --out out/sensor_errors   # 48 runs, about 4 min on 2 cores
base: ../courses/dense.yaml
set:
  sensing: {rays: 72, range: 4.0}
  avoidance.gap.heading_hold: 0.6
zip:
  sensing.noise:             [0.0, 0.01, 0.0, 0.0, 0.0, 0.0, 0.01, 0.01]
  sensing.rate:              [0, 0, 20, 0, 0, 0, 20, 20]
  sensing.heading.noise_deg: [0, 0, 0, 1, 0, 0, 1, 1]
  sensing.heading.bias_deg:  [0, 0, 0, 0, 2, 0, 2, 2]
  sensing.heading.drift_deg: [0, 0, 0, 0, 0, 0, 0.1, 0.1]
  avoidance.grasp_error:     [0, 0, 0, 0, 0, 0.05, 0.05, 0.05]
  sensing.occlusion:         [false, false, false, false, false, false, false, true]
seeds: {from: 3001, count: 6}
metrics: [obstacles.contacts, obstacles.min_clearance, goal.time]
success: ["goal.reached == true", "obstacles.contacts == 0"]
