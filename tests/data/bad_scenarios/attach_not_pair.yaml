# expect: robots.attach[0] 4
robots:
  attach:
    - [1.0]
