# The gap law's `agree` on the tuning seeds (docs/obstacles.md, "A common side when the team
# stands"): the compass gap law with the realistic sensor, `defer`, `slide` and the safety
# filter's brake as avoidance_defer.yaml runs them, without agree and with agree at 1.5, 3 and
# 6 s. A robot going round or blocked whose own velocity has stayed under a tenth of v_des
# that long takes the side of the fixed rule (towards the goal line), as every robot computes
# alike from the goal-line offset, where the two front robots had chosen opposite sides.
# Seeds 1-20 of every family: the seeds agree was built and picked on (1.5 s); the held-out
# figure is avoidance_defer.yaml's (seeds 5001-5100).
#   carry sweep assets/sweeps/avoidance_agree.yaml --out out/agree   # 320 runs; out/agree/table.md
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
    defer_safety_slide_brake: {avoidance.gap: {lookahead: 4.5, heading_hold: 0.6, defer: 0.8, slide: 0.5},
                               avoidance.safety: {enabled: true, margin: 0.1, rate: 1.0, brake: 5}}
    agree1.5: {avoidance.gap: {lookahead: 4.5, heading_hold: 0.6, defer: 0.8, slide: 0.5, agree: 1.5},
               avoidance.safety: {enabled: true, margin: 0.1, rate: 1.0, brake: 5}}
    agree3: {avoidance.gap: {lookahead: 4.5, heading_hold: 0.6, defer: 0.8, slide: 0.5, agree: 3},
             avoidance.safety: {enabled: true, margin: 0.1, rate: 1.0, brake: 5}}
    agree6: {avoidance.gap: {lookahead: 4.5, heading_hold: 0.6, defer: 0.8, slide: 0.5, agree: 6},
             avoidance.safety: {enabled: true, margin: 0.1, rate: 1.0, brake: 5}}
seeds: {from: 1, count: 20}
metrics: [obstacles.contacts, obstacles.min_clearance, goal.time, stalled]
success: ["goal.reached == true", "obstacles.contacts == 0"]
table:
  counts: {"with contact": "obstacles.contacts > 0", stalled: "stalled == true"}
  medians: [goal.time, obstacles.min_clearance]
