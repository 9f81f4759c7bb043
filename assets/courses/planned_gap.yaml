# A wall across the map with one 1.8 m opening 0.2 m off the line: OMPL finds
# the opening for the footprint grown by 0.2 m (the map ends where the wall
# does), and the team follows the goal lines through it from each robot's own
# odometry. (gap.yaml's 1.3 m opening is too tight to follow: see docs.)
name: planned_gap
description: OMPL goal lines through a 1.8 m gap in a wall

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
  goal: {position: [20.0, -2.0], tolerance: 0.5}

course:
  obstacles:
    - {type: box, center: [12.0, -3.5], size: [0.4, 5.6]}   # from y = -6.3 to -0.7
    - {type: box, center: [12.0, 3.9], size: [0.4, 5.6]}    # from y = 1.1 to 6.7

planner:
  kind: rrtconnect
  time: 5.0
  clearance: 0.2
  corner: rotate
  bounds: {min: [-3.0, -5.5], max: [23.0, 5.5]}   # the wall spans the map: only the gap is open
sensing: {rays: 24, range: 2.0, noise: 0.0}
avoidance: {enabled: true, windup: none, firas: {gain: 1.0, influence: 1.0, max_force: 0}}

simulation: {dt: 0.002, duration: 500, seed: 1}
