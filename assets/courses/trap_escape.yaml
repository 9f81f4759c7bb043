# A trap course backed out of: trap.yaml's generator on seed 4 (two concave obstacles
# across the line, open towards the team), run by the escape law (the compass gap law that
# backs off on a stall and goes round by a widening sideways search, docs/obstacles.md) with
# the ideal ring: 144 rays over 8 m seen through the team, exact, with an exact compass and
# grasp. The compass gap law stalls in this course's first trap; the result of the escape
# law is in the README. With the realistic sensor neither reaches the goal here.
name: trap_escape
description: trap course seed 4, backed out of by the escape law (ideal sensor)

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

sensing:
  rays: 144
  range: 8.0
  rate: 20
  noise: 0.0
  occlusion: false
  heading: {enabled: true, noise_deg: 0.0, bias_deg: 0.0, drift_deg: 0.0}
avoidance: {enabled: true, law: escape, grasp_error: 0.0, escape: {lookahead: 4.5, heading_hold: 0.6}}

simulation: {dt: 0.002, duration: 400, seed: 4, stop_on_stall: 30}
