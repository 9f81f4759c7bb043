# expect: zip.controller.k_i 5
base: ../../../assets/scenarios/paper_n3.yaml
zip:
  controller.k: [0.1, 0.2]
  controller.k_i: [0.01]
