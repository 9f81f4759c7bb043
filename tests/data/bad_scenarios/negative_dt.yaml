# expect: simulation.dt 4
simulation:
  duration: 10
  dt: -0.001
