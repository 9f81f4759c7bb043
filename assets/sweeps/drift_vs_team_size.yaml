# How drift and rotation fall with the team size, over random placements: N = 2 to 16,
# ten placements (seeds) each, the paper's payload and parameters otherwise.
#   carry sweep assets/sweeps/drift_vs_team_size.yaml --out out/drift_vs_team_size
base: ../scenarios/paper_n6.yaml
set:
  robots: {count: 6, placement: random, mass: 0.05, radius: 0.03}
grid:
  robots.count: [2, 3, 4, 6, 8, 12, 16]
seeds: 10
metrics: [final_drift, max_drift, total_rotation_deg, final_speed_error_fraction]
success: ["final_speed_error_fraction < 0.05"]
