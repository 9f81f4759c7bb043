# The dense course: clutter.yaml's region and sizes with 25 obstacles instead of 12, drawn
# from the seed (--set simulation.seed=N for another course). The gap law with each robot's
# compass and the 8 m, 144-ray ring, as gap_compass.yaml (the best law measured so far,
# with the ideal ring: docs/obstacles.md).
name: dense
description: the clutter course twice as dense, 25 obstacles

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
    - type: clutter
      count: 25
      region: {min: [4.0, -4.0], max: [22.0, 4.0]}
      size: [0.3, 0.6]
      shapes: [box, circle]

sensing: {rays: 144, range: 8.0, noise: 0.0}
avoidance: {enabled: true, law: gap, gap: {lookahead: 4.5, heading_hold: 0.3}}

simulation: {dt: 0.002, duration: 400, seed: 1}
