# expect: robots.attach[1] 5
robots:
  attach:
    - [1.0, 0.1]
    - [1.0, 0.1]
