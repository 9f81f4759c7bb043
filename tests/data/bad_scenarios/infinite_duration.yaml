# expect: simulation.duration 3
simulation:
  duration: .inf
