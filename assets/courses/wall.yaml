# A wall across the path, no way through within reach: the course of the safety filter
# (docs/obstacles.md, "A safety filter around any law"). paper_n6's team heads at 30 deg
# into a 12 m wall; nothing but the filter keeps it off (FIRAS at a vanishing gain, so that
# the law proposes the task's velocity unchanged). With the filter the team should stop at
# the margin and slide along the wall; with the realistic sensor below it does not
# (measured in docs/obstacles.md).
name: wall
description: paper_n6 driven at a wall; the safety filter alone keeps it off

payload: {size: [2.0, 0.8944], mass: 1.0, inertia: 0.4}
robots:
  mass: 0.05
  radius: 0.04
  attach: [[-0.55, -0.4472], [0.35, -0.4472], [1.0, 0.10], [0.60, 0.4472], [-0.30, 0.4472], [-1.0, 0.05]]
floor: {mu_f: 0.1, mu_v: 0.3}
controller: {kind: composite, k: 0.2, k_i: 0.01, gamma: 0.6, lambda: 1.0}
task: {v_des: 0.1, heading_deg: 30}

course:
  obstacles:
    - {type: box, center: [4.0, 0.0], size: [0.4, 12.0]}  # its face at x = 3.8

# The realistic sensor (docs/obstacles.md): an occluded 72-ray ring over 4 m at 20 Hz with
# 1 cm of range noise; each robot's own compass with 1 deg noise, a bias drawn with 2 deg
# spread and a drift of 0.1 deg/sqrt(s); each robot's grasp known to 5 %.
sensing:
  rays: 72
  range: 4.0
  rate: 20
  noise: 0.01
  occlusion: true
  heading: {enabled: true, noise_deg: 1.0, bias_deg: 2.0, drift_deg: 0.1}
avoidance:
  enabled: true
  law: firas
  windup: none
  grasp_error: 0.05
  firas: {gain: 1.0e-9, influence: 0.1, max_force: 0}
  safety: {enabled: true, margin: 0.1, rate: 1.0}

simulation: {dt: 0.002, duration: 120, seed: 1}
