# The safety filter's margin with the map law of avoidance_restart.yaml (progress 10, restart 15,
# the brake 5, its integral 500 and the speed limit 2, the realistic sensor), on tuning seeds
# 61-160 of every family (docs/obstacles.md, "A wider margin"): 0.1 m (the keys as shipped), 0.15
# and 0.2 m. 0.2 was picked here, for the fewest runs that touch; avoidance_margin.yaml runs it
# on the held-out seeds.
#   carry sweep assets/sweeps/avoidance_margin_tuning.yaml --out out/margin_tuning   # 1200 runs; out/margin_tuning/table.md
set:
  simulation.stop_on_stall: 30   # a team still for 30 s ends its run there: a stall
  avoidance.windup: none
  sensing: {rays: 72, range: 4.0, rate: 20, noise: 0.01, occlusion: true,
            heading: {enabled: true, noise_deg: 1.0, bias_deg: 2.0, drift_deg: 0.1}}
  avoidance.grasp_error: 0.05
  avoidance.safety: {enabled: true, margin: 0.1, rate: 1.0, brake: 5, brake_integral: 500, speed_limit: 2}
  avoidance.law: map
  avoidance.map: {lookahead: 4.5, heading_hold: 0.6, defer: 0.8, slide: 0.5, agree: 1.5, progress: 10, restart: 15}
variants:
  family:
    sparse: {base: ../courses/clutter.yaml}
    dense: {base: ../courses/dense.yaml}
    traps: {base: ../courses/trap.yaml}
    passages: {base: ../courses/passage.yaml}
  margin:
    m0.1: {avoidance.safety.margin: 0.1}
    m0.15: {avoidance.safety.margin: 0.15}
    m0.2: {avoidance.safety.margin: 0.2}
seeds: {from: 61, count: 100}
metrics: [obstacles.contacts, obstacles.min_clearance, goal.time, stalled]
success: ["goal.reached == true", "obstacles.contacts == 0"]
table:
  counts: {"with contact": "obstacles.contacts > 0", stalled: "stalled == true"}
  medians: [goal.time, obstacles.min_clearance]
