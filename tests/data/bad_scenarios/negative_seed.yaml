# expect: simulation.seed 3
simulation:
  seed: -3
