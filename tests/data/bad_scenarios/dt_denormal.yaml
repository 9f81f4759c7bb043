# expect: simulation.dt 3
simulation:
  dt: 5.0e-324
