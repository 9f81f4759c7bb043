# expect: metrics 4
base: ../../../assets/scenarios/paper_n3.yaml
seeds: 2
metrics: [final_drift, drift_max]
