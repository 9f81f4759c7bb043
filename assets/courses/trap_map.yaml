# The trap family's course of seed 18 (a tuning seed of the map law) with the map law and the
# realistic sensor: each robot remembers what its own ring has seen, in its own grid placed by
# its own odometry and compass, and once the team has stood 3 s plans (A*) its way round what
# it remembers, back out of a trap's mouth when it must; the robots that have seen that way
# lead, the others follow the team's motion (docs/obstacles.md, "A map of what each robot has
# seen"). With the same keys the compass gap law (avoidance.law=gap) stands in the first trap.
name: trap_map
description: concave traps across the line; each robot's own map of what it has seen, and a plan round it once the team stands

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
  rays: 72
  range: 4.0
  rate: 20
  noise: 0.01
  occlusion: true
  heading: {enabled: true, noise_deg: 1.0, bias_deg: 2.0, drift_deg: 0.1}
avoidance:
  enabled: true
  law: map
  grasp_error: 0.05
  map: {lookahead: 4.5, heading_hold: 0.6, defer: 0.8, slide: 0.5, agree: 1.5}
  safety: {enabled: true, margin: 0.1, rate: 1.0, brake: 5}

simulation: {dt: 0.002, duration: 400, seed: 18, stop_on_stall: 30}
