# expect: outputs.summary 3
outputs:
  summary: same.txt
  telemetry: same.txt
