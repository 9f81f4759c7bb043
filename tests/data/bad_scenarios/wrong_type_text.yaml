# expect: controller.k 3
controller:
  k: fast
