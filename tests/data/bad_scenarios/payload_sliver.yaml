# expect: payload.size 3
payload:
  size: [2.0, 5.0e-8]
