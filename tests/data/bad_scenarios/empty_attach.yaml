# expect: robots.attach 3
robots:
  attach: []
