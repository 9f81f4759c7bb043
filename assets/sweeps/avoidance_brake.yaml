# The safety filter's brake and margin with `defer` and `slide`, on tuning seeds 1-20 of every
# family (docs/obstacles.md, "Options of issue 25 on the tuning seeds"): the compass gap law
# with the realistic sensor, defer 0.8 and slide 0.5, in the safety filter with brake 2, 5 or
# 10 N s/m and margin 0.1 or 0.15 m. brake 5 at margin 0.1 was picked from this sweep for
# avoidance_defer.yaml's defer_safety_slide_brake.
#   carry sweep assets/sweeps/avoidance_brake.yaml --out out/brake   # 480 runs; out/brake/table.md
set:
  simulation.stop_on_stall: 30   # a team still for 30 s ends its run there: a stall
  avoidance.law: gap
  avoidance.windup: none
  sensing: {rays: 72, range: 4.0, rate: 20, noise: 0.01, occlusion: true,
            heading: {enabled: true, noise_deg: 1.0, bias_deg: 2.0, drift_deg: 0.1}}
  avoidance.grasp_error: 0.05
variants:
  family:
    sparse: {base: ../courses/clutter.yaml}
    dense: {base: ../courses/dense.yaml}
    traps: {base: ../courses/trap.yaml}
    passages: {base: ../courses/passage.yaml}
  option:
    b2_m1: {avoidance.gap: {lookahead: 4.5, heading_hold: 0.6, defer: 0.8, slide: 0.5},
             avoidance.safety: {enabled: true, margin: 0.1, rate: 1.0, brake: 2}}
    b2_m15: {avoidance.gap: {lookahead: 4.5, heading_hold: 0.6, defer: 0.8, slide: 0.5},
             avoidance.safety: {enabled: true, margin: 0.15, rate: 1.0, brake: 2}}
    b5_m1: {avoidance.gap: {lookahead: 4.5, heading_hold: 0.6, defer: 0.8, slide: 0.5},
             avoidance.safety: {enabled: true, margin: 0.1, rate: 1.0, brake: 5}}
    b5_m15: {avoidance.gap: {lookahead: 4.5, heading_hold: 0.6, defer: 0.8, slide: 0.5},
             avoidance.safety: {enabled: true, margin: 0.15, rate: 1.0, brake: 5}}
    b10_m1: {avoidance.gap: {lookahead: 4.5, heading_hold: 0.6, defer: 0.8, slide: 0.5},
             avoidance.safety: {enabled: true, margin: 0.1, rate: 1.0, brake: 10}}
    b10_m15: {avoidance.gap: {lookahead: 4.5, heading_hold: 0.6, defer: 0.8, slide: 0.5},
             avoidance.safety: {enabled: true, margin: 0.15, rate: 1.0, brake: 10}}
seeds: {from: 1, count: 20}
metrics: [obstacles.contacts, obstacles.min_clearance, goal.time, stalled]
success: ["goal.reached == true", "obstacles.contacts == 0"]
table:
  counts: {"with contact": "obstacles.contacts > 0", stalled: "stalled == true"}
  medians: [goal.time, obstacles.min_clearance]
