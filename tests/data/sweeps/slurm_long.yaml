# A sweep for the Slurm test that cancels and kills tasks halfway: 24 runs of paper_n3's
# 300 s (about 0.4 s each), so each of two array tasks works for several seconds.
base: ../../../assets/scenarios/paper_n3.yaml
seeds: 24
metrics: [final_drift, total_rotation_deg, final_speed_error_fraction]
