# A narrow gap: a wall across the path with a 1.3 m opening whose centre is
# 0.2 m off the straight line. The team is 0.97 m wide and must find the
# opening with its own sensors. The hardest course: see docs/obstacles.md.
name: gap
description: a wall across the path with a 1.3 m gap, 0.2 m off the line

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

sensing: {rays: 24, range: 2.0, noise: 0.0}
avoidance: {enabled: true, windup: freeze, firas: {gain: 1.0, influence: 1.5, max_force: 0}}

simulation: {dt: 0.002, duration: 400, seed: 1}
