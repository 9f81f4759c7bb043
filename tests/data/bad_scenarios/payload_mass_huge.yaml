# expect: payload.mass 3
payload:
  mass: 1.0e39
