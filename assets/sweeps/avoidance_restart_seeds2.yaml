# avoidance_restart.yaml's map law (restart 15, progress 10, realistic sensor, the safety
# filter with its brake, integral and speed limit) on a second set of held-out seeds,
# 5101-5200 (docs/obstacles.md, "A second set of held-out seeds"): seeds no sweep had run
# before, none watched or traced while any key was picked. The same keys as on 5001-5100, to
# show how far one set of 100 courses per family is from another.
#   carry sweep assets/sweeps/avoidance_restart_seeds2.yaml --out out/restart_seeds2   # 400 runs; out/restart_seeds2/table.md
set:
  simulation.stop_on_stall: 30   # a team still for 30 s ends its run there: a stall
  avoidance.windup: none
  sensing: {rays: 72, range: 4.0, rate: 20, noise: 0.01, occlusion: true,
            heading: {enabled: true, noise_deg: 1.0, bias_deg: 2.0, drift_deg: 0.1}}
  avoidance.grasp_error: 0.05
  avoidance.safety: {enabled: true, margin: 0.1, rate: 1.0, brake: 5, brake_integral: 500, speed_limit: 2}
  avoidance.law: map
variants:
  family:
    sparse: {base: ../courses/clutter.yaml}
    dense: {base: ../courses/dense.yaml}
    traps: {base: ../courses/trap.yaml}
    passages: {base: ../courses/passage.yaml}
  option:
    map_restart: {avoidance.map: {lookahead: 4.5, heading_hold: 0.6, defer: 0.8, slide: 0.5, agree: 1.5, progress: 10, restart: 15}}
seeds: {from: 5101, count: 100}
metrics: [obstacles.contacts, obstacles.min_clearance, goal.time, stalled]
success: ["goal.reached == true", "obstacles.contacts == 0"]
table:
  counts: {"with contact": "obstacles.contacts > 0", stalled: "stalled == true"}
  medians: [goal.time, obstacles.min_clearance]
