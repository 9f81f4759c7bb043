# An obstacle 0.1 m from the payload at its start: clear of the team itself, but
# inside the planner's 0.3 m clearance.
task:
  v_des: 0.1
  goal: {position: [10.0, 0.0], tolerance: 0.5}
course:
  obstacles:
    - {type: circle, center: [1.5, 0.0], radius: 0.35}
planner: {kind: rrtconnect, time: 1.0, clearance: 0.3}
