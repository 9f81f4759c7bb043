# expect: payload.inertia 4
payload:
  mass: 1.0
  inertia: 0
