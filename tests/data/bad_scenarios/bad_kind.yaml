# expect: controller.kind 3
controller:
  kind: pid
