# paper_n6 with a desired speed that varies: v_des(t) = 0.1 (1 + 0.5 sin(2 pi t / 20 s)) m/s,
# which every robot evaluates from its own clock (no communication). The question it asks:
# with the speed varying, can the regressor tell Coulomb from viscous friction? (At
# constant speed it cannot; docs/model.md reports what the estimates do here.)
name: speed_profile
description: paper_n6 with a sinusoidal v_des(t)

payload:
  size: [2.0, 0.8944]
  mass: 1.0
  inertia: 0.4

robots:
  mass: 0.05
  radius: 0.04
  attach:
    - [-0.55, -0.4472]
    - [ 0.35, -0.4472]
    - [ 1.0,   0.10]
    - [ 0.60,  0.4472]
    - [-0.30,  0.4472]
    - [-1.0,   0.05]

floor: {mu_f: 0.1, mu_v: 0.3}
controller: {kind: composite, k: 0.2, k_i: 0.01, gamma: 0.6, lambda: 1.0}
task:
  v_des: 0.1            # the mean [m/s]
  heading_deg: 30
  # kind: piecewise with points: [[t, v], ...] (linear between, held after the last)
  # gives ramps and steps instead.
  speed_profile: {kind: sine, amplitude: 0.5, period: 20}
simulation: {dt: 0.002, duration: 300, seed: 1}
