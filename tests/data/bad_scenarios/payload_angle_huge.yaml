# expect: payload.angle 3
payload:
  angle: 1.0e39
