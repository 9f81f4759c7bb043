# The gap course passed through its opening, by each robot's own sensing alone with the
# realistic sensor: the compass gap law with `defer` (the robots that the payload hides the
# way ahead from track the team's motion) in the safety filter, and a footprint grown by 5 cm
# instead of 15 (the opening leaves 16.5 cm a side). Noise seed 6, picked by looking: of
# noise seeds 1-20 with these keys, 4 go through the opening (6, 11, 17, 18), 12 round the
# wall's ends (10 of them after a contact) and 4 stop part of the way along it
# (assets/sweeps/gap_defer_seeds.yaml, docs/obstacles.md).
name: gap_defer
description: the gap course through its opening with defer in the safety filter, realistic sensor

payload: {size: [2.0, 0.8944], mass: 1.0, inertia: 0.4}
robots:
  mass: 0.05
  radius: 0.04
  attach: [[1.0, 0.4472], [0.0, 0.4472], [-1.0, 0.4472], [-1.0, -0.4472], [0.0, -0.4472], [1.0, -0.4472]]
floor: {mu_f: 0.1, mu_v: 0.3}
controller: {kind: composite, k: 0.2, k_i: 0.01, gamma: 0.6, lambda: 1.0}
task:
  v_des: 0.1
  heading_deg: 0
  goal: {position: [26.0, 0.0], tolerance: 1.5}

course:
  obstacles:
    - {type: box, center: [12.0, -3.25], size: [0.4, 5.6]}  # from y = -6.05 to -0.45
    - {type: box, center: [12.0, 3.65], size: [0.4, 5.6]}   # from y = 0.85 to 6.45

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
  law: gap
  grasp_error: 0.05
  gap: {lookahead: 4.5, heading_hold: 0.6, defer: 0.8, clearance: 0.05}
  safety: {enabled: true, margin: 0.05, rate: 1.0}

simulation: {dt: 0.002, duration: 400, seed: 6}
