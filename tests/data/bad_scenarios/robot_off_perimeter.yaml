# expect: robots.attach[1] 7
payload:
  size: [2.0, 1.0]
robots:
  attach:
    - [1.0, 0.0]
    - [0.2, 0.1]
