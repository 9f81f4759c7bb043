# expect: seeds 3
base: ../../../assets/scenarios/paper_n3.yaml
seeds: [1, two]
