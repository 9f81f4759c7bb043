# expect: robots.attach 3
robots:
  attach: [[1.0, 0.0]]
  count: 1
