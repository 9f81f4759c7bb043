# expect: count 3
base: ../../../assets/scenarios/paper_n3.yaml
seeds: {from: 5, count: 0}
