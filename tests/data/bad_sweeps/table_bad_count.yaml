# expect: table.counts.slow 5
base: ../../../assets/scenarios/paper_n3.yaml
seeds: 2
table:
  counts: {slow: "final_speed_err > 0.1"}
