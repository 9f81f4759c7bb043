# What adaptation buys: the PI law against the paper's composite adaptive law, each
# over twenty random placements of six robots.
#   carry sweep assets/sweeps/pi_vs_composite.yaml --out out/pi_vs_composite
base: ../scenarios/paper_n6.yaml
set:
  robots: {count: 6, placement: random, mass: 0.05, radius: 0.03}
grid:
  controller.kind: [pi, composite]
seeds: 20
metrics: [final_sigma_x, final_drift, total_rotation_deg, final_speed_error_fraction, time_within_5pct]
success: ["final_speed_error_fraction < 0.05"]
