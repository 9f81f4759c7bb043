# expect: outputs.telemetry 3
outputs:
  telemetry: ..
