# expect: outputs.telemetry_interval 3
outputs:
  telemetry_interval: 1.0e300
