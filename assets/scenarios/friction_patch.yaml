# paper_n6 crossing a stripe of floor with twice the Coulomb coefficient
# (mu_f 0.2 against 0.1) between 8 and 14 m along its line. The speed dips as the
# payload enters, the robots' Coulomb estimates re-adapt, and the team is back near
# v_des while still on the patch; it overshoots as it leaves and re-adapts again.
name: friction_patch
description: paper_n6 across a stripe of twice mu_f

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

floor:
  mu_f: 0.1
  mu_v: 0.3
  # With patches the weight rests on support points: the payload's mass over a grid of
  # 8 x 4 cells of its footprint, each robot's at its attachment point. Each point has
  # the mu of the patch under it (the last listed that holds it), else the floor's.
  support_grid: [8, 4]
  patches:
    # 6 m along the heading (30 deg), 20 m across, centred 11 m from the start.
    - {type: box, center: [9.526, 5.5], size: [6, 20], angle_deg: 30, mu_f: 0.2}

controller: {kind: composite, k: 0.2, k_i: 0.01, gamma: 0.6, lambda: 1.0}
task: {v_des: 0.1, heading_deg: 30}
simulation: {dt: 0.002, duration: 300, seed: 1}
