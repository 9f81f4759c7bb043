# A trap course: two concave obstacles (U or L walls) across the line, open towards the
# team, mouths 2.5-4 m wide and 1.5-6 m deep (deeper than a 4 m ring in some seeds), drawn
# from the seed (--set simulation.seed=N for another course). The gap law with each robot's
# compass and the 8 m, 144-ray ring, as gap_compass.yaml. No law of carry backs out of a
# trap yet: a team that enters one deeper than its lookahead stalls there (issue: traps).
name: trap
description: concave traps across the line, open towards the team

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

sensing: {rays: 144, range: 8.0, noise: 0.0}
avoidance: {enabled: true, law: gap, gap: {lookahead: 4.5, heading_hold: 0.3}}

simulation: {dt: 0.002, duration: 400, seed: 1}
