# expect: payload.position 3
payload:
  position: [1.0e39, 0.0]
