# expect: controller.control_dt 3
controller:
  control_dt: 4294967.296
