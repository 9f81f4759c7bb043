# expect: grid.controller.k 4
base: ../../../assets/scenarios/paper_n3.yaml
grid:
  controller.k: []
