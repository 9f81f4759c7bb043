# The goal lies outside the planner's map.
task:
  v_des: 0.1
  goal: {position: [30.0, 0.0], tolerance: 0.5}
planner:
  kind: rrtconnect
  bounds: {min: [-5.0, -5.0], max: [20.0, 5.0]}
