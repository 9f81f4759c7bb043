# expect: controller.gain 4
base: ../../../assets/scenarios/paper_n3.yaml
grid:
  controller.gain: [0.1, 0.2]
