# expect: seeds 3
base: ../../../assets/scenarios/paper_n3.yaml
seeds: {from: 18446744073709551615, count: 2}
