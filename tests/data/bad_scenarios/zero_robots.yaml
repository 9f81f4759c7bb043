# expect: robots.count 3
robots:
  count: 0
  placement: even
