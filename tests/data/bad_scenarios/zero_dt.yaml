# expect: simulation.dt 3
simulation:
  dt: 0
