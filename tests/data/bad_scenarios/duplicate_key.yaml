# expect: payload.mass 4
payload:
  mass: 1.0
  mass: 2.0
