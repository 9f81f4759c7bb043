# expect: simulation.duration 4
simulation:
  dt: 1.0e-6
  duration: 1.0e6
