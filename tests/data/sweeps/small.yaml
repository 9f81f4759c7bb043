# A small sweep for the tests: 2 random teams x 2 gain pairs (zipped) x 3 seeds = 12 runs of 20 s.
base: ../../../assets/scenarios/paper_n6.yaml
set: {simulation.duration: 20}
grid:
  robots: [{count: 3, placement: random}, {count: 6, placement: random}]
zip:
  controller.k: [0.2, 0.4]
  controller.k_i: [0.01, 0.02]
seeds: 3
metrics: [final_drift, total_rotation_deg, final_speed_error_fraction, completed]
success: ["final_speed_error_fraction < 0.05"]
