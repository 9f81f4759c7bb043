# Named variants for the tests: 2 laws x 2 payload files (one the base, one named by its
# variant) x 2 seeds = 8 runs of 20 s, with a table of counts and medians.
base: ../../../assets/scenarios/paper_n3.yaml
set: {simulation.duration: 20}
variants:
  law:
    pi: {controller.kind: pi}
    composite: {controller.kind: composite, controller.k: 0.3}
  team:
    three: {}
    six: {base: ../../../assets/scenarios/paper_n6.yaml}
seeds: 2
metrics: [final_drift, final_speed_error_fraction, time_within_5pct]
success: ["final_speed_error_fraction < 0.01"]
table:
  counts: {"slow": "final_speed_error_fraction > 0.005", "settled": "time_within_5pct != null"}
  medians: [final_drift, time_within_5pct]
