# expect: controller.k 4
base: ../../../assets/scenarios/paper_n3.yaml
zip:
  controller.k: [0.1, fast]
