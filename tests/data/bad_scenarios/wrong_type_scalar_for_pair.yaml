# expect: payload.size 3
payload:
  size: 2.0
