# trap.yaml's course of seed 1 (two concave obstacles across the line) with the gap law
# deferring to the robots that see (avoidance.gap.defer, docs/obstacles.md) inside the safety
# filter, realistic sensor: the robots that the payload hides the way ahead from track the
# payload's translation, from their own velocity and compass, instead of pulling home; a front
# robot blocked on its side slides along what blocks it (avoidance.gap.slide). Seed 1 is a
# tuning seed (the held-out rates: assets/sweeps/avoidance_defer.yaml); on it the compass gap
# law alone runs into the first trap (3603 contacts in 400 s), and without slide the team stalls.
name: trap_defer
description: concave traps across the line; the gap law deferring to the robots that see and sliding when blocked, in the safety filter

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
  generators:
    - {type: trap, from: [3.0, 0.0], to: [23.0, 0.0], count: 2, width: [2.5, 4.0], depth: [1.5, 6.0], offset: 0.8}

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
  gap: {lookahead: 4.5, heading_hold: 0.6, defer: 0.8, slide: 0.5}
  safety: {enabled: true, margin: 0.1, rate: 1.0}

simulation: {dt: 0.002, duration: 400, seed: 1}
