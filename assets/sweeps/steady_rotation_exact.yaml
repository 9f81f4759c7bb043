# The steady-state rotation against the robots' placement (issue 28, docs/analysis.md):
# 100 random placements for each N, the paper's payload, friction and gains, with every
# robot's estimates held at an equal share of the floor's resistance (the PI law of eq. 3
# with theta0 = [m/N, mu_f m g/N d, mu_v/N]: estimation errors zero from the start, the
# assumption of eq. (29)). 600 s: the rotation is within 0.2 deg of its value at 3000 s on
# the slowest placement looked at (docs/analysis.md, "How long").
#   carry sweep assets/sweeps/steady_rotation_exact.yaml --out out/steady_rotation_exact
base: ../scenarios/paper_n6.yaml
set:
  robots: {count: 6, placement: random, mass: 0.05, radius: 0.03}
  controller: {kind: pi, k: 0.2, k_i: 0.01}
  simulation.duration: 600
  outputs.telemetry_interval: 10
# theta0 for m = 1 + 0.05 N kg, mu_f m g = 0.981 m N along the heading (30 deg), mu_v = 0.3.
zip:
  robots.count: [2, 3, 4, 6, 8, 12, 16]
  controller.theta0:
    - [0.55, 0.4672640066, 0.269775, 0.15]
    - [0.3833333333, 0.3256688531, 0.188025, 0.1]
    - [0.3, 0.2548712763, 0.14715, 0.075]
    - [0.2166666667, 0.1840736996, 0.106275, 0.05]
    - [0.175, 0.1486749112, 0.0858375, 0.0375]
    - [0.1333333333, 0.1132761228, 0.0654, 0.025]
    - [0.1125, 0.0955767286, 0.05518125, 0.01875]
seeds: 100
metrics: [total_rotation_deg, final_sigma_x, final_drift, final_speed_error_fraction,
          prediction.theta_ss_deg, prediction.error_norm, prediction.simulated_error_norm,
          prediction.steady_theta_ss_deg, prediction.steady_error_norm,
          prediction.rho, prediction.b, prediction.beta_deg, prediction.D, prediction.arm_sum]
