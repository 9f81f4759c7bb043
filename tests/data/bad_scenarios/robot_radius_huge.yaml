# expect: robots.radius 3
robots:
  radius: 1.0e20
