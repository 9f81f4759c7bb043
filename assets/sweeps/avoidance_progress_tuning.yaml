# The map law's progress trigger on the tuning seeds (docs/obstacles.md, "Planning when the
# team makes no headway"): the map law as avoidance_speed_limit.yaml runs it (realistic
# sensor, defer, slide, agree, the safety filter with its brake 5, brake_integral 500 and
# speed_limit 2) with avoidance.map.progress off (as shipped before), 10 and 20 s: a robot
# whose odometry shows the payload's centre gained under a quarter of v_des x progress along
# the line in the last `progress` seconds plans as when the team stands (a team sliding along a
# wall, away from the opening, never stands). Seeds 1-60 of every family: the seeds the
# window was picked on; the held-out figure is avoidance_progress.yaml's.
#   carry sweep assets/sweeps/avoidance_progress_tuning.yaml --out out/progress_tuning   # 720 runs
set:
  simulation.stop_on_stall: 30   # a team still for 30 s ends its run there: a stall
  avoidance.windup: none
  sensing: {rays: 72, range: 4.0, rate: 20, noise: 0.01, occlusion: true,
            heading: {enabled: true, noise_deg: 1.0, bias_deg: 2.0, drift_deg: 0.1}}
  avoidance.grasp_error: 0.05
  avoidance.safety: {enabled: true, margin: 0.1, rate: 1.0, brake: 5, brake_integral: 500, speed_limit: 2}
  avoidance.law: map
  avoidance.map: {lookahead: 4.5, heading_hold: 0.6, defer: 0.8, slide: 0.5, agree: 1.5}
variants:
  family:
    sparse: {base: ../courses/clutter.yaml}
    dense: {base: ../courses/dense.yaml}
    traps: {base: ../courses/trap.yaml}
    passages: {base: ../courses/passage.yaml}
  progress:
    off: {avoidance.map.progress: 0}
    10s: {avoidance.map.progress: 10}
    20s: {avoidance.map.progress: 20}
seeds: {from: 1, count: 60}
metrics: [obstacles.contacts, obstacles.min_clearance, goal.time, stalled]
success: ["goal.reached == true", "obstacles.contacts == 0"]
table:
  counts: {"with contact": "obstacles.contacts > 0", stalled: "stalled == true"}
  medians: [goal.time, obstacles.min_clearance]
