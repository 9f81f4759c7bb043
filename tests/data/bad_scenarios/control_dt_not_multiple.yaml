# expect: controller.control_dt 5
simulation:
  dt: 0.002
controller:
  control_dt: 0.003
