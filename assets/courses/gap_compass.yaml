# The narrow-gap course (gap.yaml: a wall across the path, 5.6 m each side of a 1.3 m
# opening 0.2 m off the line) with the gap law, each robot's compass
# (avoidance.gap.heading_hold) and a 144-ray, 8 m range sensor. No map, no plan, no message:
# each robot steers from its own rays, velocity, odometry and compass. The team does not
# take the opening (0.97 m wide, with 0.15 m clearance each side it needs 1.27 m): it
# slides along the wall, sees its end and goes round it, 6.5 m off the line, and back.
name: gap_compass
description: the gap course by local avoidance alone, round the wall's end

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

sensing: {rays: 144, range: 8.0, noise: 0.0, occlusion: false}  # the ideal ring: through the team
# The hold rate and lookahead picked on the clutter tuning seeds 1-40 (docs/obstacles.md).
avoidance: {enabled: true, law: gap, gap: {lookahead: 4.5, heading_hold: 0.3}}

simulation: {dt: 0.002, duration: 400, seed: 1}
