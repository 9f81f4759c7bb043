# expect: success 4
base: ../../../assets/scenarios/paper_n3.yaml
seeds: 2
success: ["obstacles.collisions == 0"]
