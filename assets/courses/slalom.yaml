# A slalom: four posts alternate left and right of the straight path, each
# reaching into it, so the team must weave. Each robot only feels what it
name: slalom
description: four posts alternating across the straight path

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
    - {type: slalom, from: [0.0, 0.0], to: [25.0, 0.0], posts: 4, offset: 0.8, radius: 0.4}

sensing: {rays: 24, range: 2.0, noise: 0.0}
avoidance: {enabled: true, windup: none, firas: {gain: 1.0, influence: 1.5, max_force: 0}}

simulation: {dt: 0.002, duration: 400, seed: 1}
