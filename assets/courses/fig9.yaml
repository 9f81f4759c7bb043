# A course like the paper's Fig. 9: six robots carry the payload along +x past a
# few obstacles that stand partly in the straight path. Each robot adds the
# repulsive term of the points its own range sensor sees; nobody knows where the
# payload is.
name: fig9
description: Fig. 9-like course, six robots, obstacles near the straight path

payload: {size: [2.0, 0.8944], mass: 1.0, inertia: 0.4}
robots:
  mass: 0.05
  radius: 0.04
  # Four at the corners, where the payload meets an obstacle first, two mid-side.
  attach: [[1.0, 0.4472], [0.0, 0.4472], [-1.0, 0.4472], [-1.0, -0.4472], [0.0, -0.4472], [1.0, -0.4472]]
floor: {mu_f: 0.1, mu_v: 0.3}
controller: {kind: composite, k: 0.2, k_i: 0.01, gamma: 0.6, lambda: 1.0}
task:
  v_des: 0.1
  heading_deg: 0
  goal: {position: [22.0, 0.0], tolerance: 1.0}

course:
  obstacles:
    - {type: circle, center: [5.0, 0.9], radius: 0.5}
    - {type: circle, center: [10.0, -1.0], radius: 0.6}
    - {type: box, center: [15.0, 0.85], size: [0.7, 0.7], angle_deg: 20}

sensing: {rays: 24, range: 2.0, noise: 0.0}
avoidance: {enabled: true, windup: none, firas: {gain: 1.0, influence: 1.5, max_force: 0}}

simulation: {dt: 0.002, duration: 300, seed: 1}
