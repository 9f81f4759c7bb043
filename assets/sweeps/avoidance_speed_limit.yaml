# The safety brake's speed limit on held-out seeds (docs/obstacles.md, "A speed limit in the
# brake"): avoidance_brake_integral.yaml's two options (the compass gap law and the map law,
# with defer, slide, agree and the realistic sensor, in the safety filter with its brake 5 and
# brake_integral 500) with avoidance.safety.speed_limit 2: each robot brakes the part of its own
# speed beyond 2 v_des like a breach, against the bursts of a team whose estimates wound up
# while it stood. 2 was picked on tuning seeds 1-60 of every family
# (avoidance_speed_limit_tuning.yaml); seeds 5001-5100 are the benchmark's held-out seeds, run
# once after it was picked.
#   carry sweep assets/sweeps/avoidance_speed_limit.yaml --out out/speed_limit   # 800 runs; out/speed_limit/table.md
set:
  simulation.stop_on_stall: 30   # a team still for 30 s ends its run there: a stall
  avoidance.windup: none
  sensing: {rays: 72, range: 4.0, rate: 20, noise: 0.01, occlusion: true,
            heading: {enabled: true, noise_deg: 1.0, bias_deg: 2.0, drift_deg: 0.1}}
  avoidance.grasp_error: 0.05
  avoidance.safety: {enabled: true, margin: 0.1, rate: 1.0, brake: 5, brake_integral: 500, speed_limit: 2}
variants:
  family:
    sparse: {base: ../courses/clutter.yaml}
    dense: {base: ../courses/dense.yaml}
    traps: {base: ../courses/trap.yaml}
    passages: {base: ../courses/passage.yaml}
  option:
    gap_agree: {avoidance.law: gap, avoidance.gap: {lookahead: 4.5, heading_hold: 0.6, defer: 0.8, slide: 0.5, agree: 1.5}}
    map: {avoidance.law: map, avoidance.map: {lookahead: 4.5, heading_hold: 0.6, defer: 0.8, slide: 0.5, agree: 1.5}}
seeds: {from: 5001, count: 100}
metrics: [obstacles.contacts, obstacles.min_clearance, goal.time, stalled]
success: ["goal.reached == true", "obstacles.contacts == 0"]
table:
  counts: {"with contact": "obstacles.contacts > 0", stalled: "stalled == true"}
  medians: [goal.time, obstacles.min_clearance]
