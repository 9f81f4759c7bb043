# The same 100 random placements for each N as steady_rotation_exact.yaml, with the paper's
# composite adaptive law (eqs. 3, 17-22) from zero estimates, as in its Section V. 600 s is
# far from its steady state: its estimates slide along the line of parameters that explain
# the power at one speed, and the payload keeps turning for tens of thousands of seconds
# (docs/analysis.md); this sweep shows where the paper's own runs stand after twice its 300 s.
#   carry sweep assets/sweeps/steady_rotation_adaptive.yaml --out out/steady_rotation_adaptive
base: ../scenarios/paper_n6.yaml
set:
  robots: {count: 6, placement: random, mass: 0.05, radius: 0.03}
  simulation.duration: 600
  outputs.telemetry_interval: 10
grid:
  robots.count: [2, 3, 4, 6, 8, 12, 16]
seeds: 100
metrics: [total_rotation_deg, final_sigma_x, final_drift, final_speed_error_fraction,
          prediction.theta_ss_deg, prediction.error_norm, prediction.simulated_error_norm,
          prediction.steady_theta_ss_deg, prediction.steady_error_norm,
          prediction.rho, prediction.b, prediction.beta_deg, prediction.D, prediction.arm_sum,
          prediction.own_steady_theta_deg, estimates.coulomb_sum_along_heading, estimates.viscous_sum]
