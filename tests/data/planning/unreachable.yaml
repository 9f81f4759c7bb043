# The goal is walled in on all four sides: no path exists.
task:
  v_des: 0.1
  goal: {position: [10.0, 0.0], tolerance: 0.5}
course:
  obstacles:
    - {type: polyline, points: [[7.0, -3.0], [13.0, -3.0], [13.0, 3.0], [7.0, 3.0], [7.0, -3.0]]}
planner: {kind: rrtconnect, time: 1.0, clearance: 0.2}
