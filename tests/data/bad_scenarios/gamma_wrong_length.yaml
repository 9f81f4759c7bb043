# expect: controller.gamma 3
controller:
  gamma: [0.6, 0.6]
