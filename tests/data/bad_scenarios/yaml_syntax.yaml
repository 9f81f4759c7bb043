# expect: YAML 4
payload:
  size: [2.0, 1.0
robots: {count: 3}
