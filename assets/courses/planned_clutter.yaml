# Planned goal lines through dense clutter: forty seeded boxes and discs between
# the start and a goal up and to the right. OMPL (RRTConnect) plans a path for the
# payload's footprint grown by 0.3 m; each robot follows the goal lines from its
# own odometry and keeps the repulsive term on for what the plan did not foresee.
name: planned_clutter
description: OMPL goal lines through forty seeded obstacles

payload: {size: [2.0, 0.8944], mass: 1.0, inertia: 0.4}
robots:
  mass: 0.05
  radius: 0.04
  attach: [[1.0, 0.4472], [0.0, 0.4472], [-1.0, 0.4472], [-1.0, -0.4472], [0.0, -0.4472], [1.0, -0.4472]]
floor: {mu_f: 0.1, mu_v: 0.3}
controller: {kind: composite, k: 0.2, k_i: 0.01, gamma: 0.6, lambda: 1.0}
task:
  v_des: 0.1
  heading_deg: 0          # unused: the goal lines set the headings
  goal: {position: [24.0, 4.0], tolerance: 0.5}

course:
  generators:
    - type: clutter
      count: 40
      region: {min: [3.0, -5.0], max: [22.0, 9.0]}
      size: [0.4, 0.9]
      shapes: [box, circle]
      seed: 2              # the map; simulation.seed drives the planner

planner: {kind: rrtconnect, time: 5.0, clearance: 0.3, corner: rotate}
sensing: {rays: 24, range: 2.0, noise: 0.0}
avoidance: {enabled: true, windup: none, firas: {gain: 1.0, influence: 1.0, max_force: 0}}

simulation: {dt: 0.002, duration: 500, seed: 8}
