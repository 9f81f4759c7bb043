# How much the paper's team takes: the speed error and drift of paper_n6 against the
# number of robots that stop pushing at t = 100 s (drawn from each seed) and against the
# noise of every robot's velocity measurement (Gaussian sigma per axis).
#   carry sweep assets/sweeps/robustness.yaml --out out/robustness
base: ../scenarios/failures_n6.yaml
set:
  robots.failures: [{count: 0, time: 100, mode: stop}]
grid:
  robots.failures.0.count: [0, 1, 2, 3, 4, 5]
  robots.velocity_sensor.noise: [0, 0.005, 0.02, 0.05]
seeds: 10
metrics: [final_speed_error_fraction, max_drift, final_drift, total_rotation_deg, time_within_5pct]
success: ["final_speed_error_fraction < 0.05"]
