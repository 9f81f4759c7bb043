# A passage course: two walls across the line, each with one opening 1.3 to 2 times the
# footprint's width (the footprint, payload and robots, is 0.97 m across: 1.27-1.94 m), off
# the line by up to 0.5 m, drawn from the seed (--set simulation.seed=N): the benchmark's
# "passages" family; gap.yaml is one such wall by hand. The gap law with each robot's
# compass did best there with the realistic sensor: 35 of 100 held-out courses.
name: passage
description: walls across the line, each with one opening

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
    - {type: passage, from: [2.0, 0.0], to: [24.0, 0.0], walls: 2, opening: [1.27, 1.94], offset: 0.5, span: 10.0}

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
avoidance: {enabled: true, law: gap, grasp_error: 0.05, gap: {lookahead: 4.5, heading_hold: 0.6}}

simulation: {dt: 0.002, duration: 400, seed: 1}
