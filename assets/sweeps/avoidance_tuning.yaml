# Tuning runs of the options of issue 25 (docs/obstacles.md): the compass gap law with the
# realistic sensor, plain, with `follow` and `lead`, wrapped in the safety filter (with and
# without its brake), with `defer` (alone, in the safety filter, there with `slide`, and with
# the filter's brake too), and the escape law at its defaults. On tuning seeds 1-20 of every family: these are the seeds looked at
# while the options were built and their values picked; the held-out figures are
# avoidance_benchmark.yaml's (seeds 5001-5100).
#   carry sweep assets/sweeps/avoidance_tuning.yaml --out out/tuning   # 720 runs; out/tuning/table.md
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
    plain: {avoidance.gap: {lookahead: 4.5, heading_hold: 0.6}}
    follow_lead: {avoidance.gap: {lookahead: 4.5, heading_hold: 0.6, follow: 0.8, lead: 0.5}}
    safety: {avoidance.gap: {lookahead: 4.5, heading_hold: 0.6},
             avoidance.safety: {enabled: true, margin: 0.1, rate: 1.0}}
    safety_brake: {avoidance.gap: {lookahead: 4.5, heading_hold: 0.6},
                   avoidance.safety: {enabled: true, margin: 0.1, rate: 1.0, brake: 5}}
    defer: {avoidance.gap: {lookahead: 4.5, heading_hold: 0.6, defer: 0.8}}
    defer_safety: {avoidance.gap: {lookahead: 4.5, heading_hold: 0.6, defer: 0.8},
                   avoidance.safety: {enabled: true, margin: 0.1, rate: 1.0}}
    defer_safety_slide: {avoidance.gap: {lookahead: 4.5, heading_hold: 0.6, defer: 0.8, slide: 0.5},
                         avoidance.safety: {enabled: true, margin: 0.1, rate: 1.0}}
    defer_safety_slide_brake: {avoidance.gap: {lookahead: 4.5, heading_hold: 0.6, defer: 0.8, slide: 0.5},
                               avoidance.safety: {enabled: true, margin: 0.1, rate: 1.0, brake: 5}}
    escape: {avoidance.law: escape, avoidance.escape: {lookahead: 4.5, heading_hold: 0.6}}
seeds: {from: 1, count: 20}
metrics: [obstacles.contacts, obstacles.min_clearance, goal.time, stalled]
success: ["goal.reached == true", "obstacles.contacts == 0"]
table:
  counts: {"with contact": "obstacles.contacts > 0", stalled: "stalled == true", diverged: "diverged == true",
           "welds broke": "welds_failed == true"}
  medians: [goal.time, obstacles.min_clearance]
