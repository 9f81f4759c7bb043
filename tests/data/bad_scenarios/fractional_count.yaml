# expect: robots.count 3
robots:
  count: 2.5
