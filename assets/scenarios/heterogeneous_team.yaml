# A team of unlike robots: two heavy ones with a stiffer gain, one that adapts slowly
# and one with a weaker motor. Each runs the same law with its own parameters and still
# only its own velocity. Robots are numbered 1 to N, as in the telemetry's columns.
name: heterogeneous_team
description: paper_n6 with robots of different masses, gains, adaptation rates and motors

payload:
  size: [2.0, 0.8944]
  mass: 1.0
  inertia: 0.4

robots:
  mass: 0.05              # every robot's unless overridden
  radius: 0.04
  attach:
    - [-0.55, -0.4472]
    - [ 0.35, -0.4472]
    - [ 1.0,   0.10]
    - [ 0.60,  0.4472]
    - [-0.30,  0.4472]
    - [-1.0,   0.05]
  overrides:
    - {robot: 1, mass: 0.3, controller: {k: 0.4}}
    - {robot: 4, mass: 0.3, controller: {k: 0.4}}
    - {robot: 2, controller: {gamma: [0.6, 0.1, 0.1, 0.1]}}   # slow adaptation
    - {robot: 6, max_force: 0.15}                             # a weaker motor

floor: {mu_f: 0.1, mu_v: 0.3}
controller: {kind: composite, k: 0.2, k_i: 0.01, gamma: 0.6, lambda: 1.0}
task: {v_des: 0.1, heading_deg: 30}
simulation: {dt: 0.002, duration: 300, seed: 1}
