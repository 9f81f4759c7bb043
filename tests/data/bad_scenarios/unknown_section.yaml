# expect: planner 4
simulation:
  dt: 0.002
planner: {kind: rrt}
