# The gap law's `defer` on held-out seeds (docs/obstacles.md, "Deferring to the robots that
# see"): the compass gap law with the realistic sensor, in the safety filter, with defer, with
# both, with both and `slide`, with those and the filter's brake, and with `agree` too. Robots that the payload
# hides the way ahead from (by their grasp) track the team's translation, from their own
# velocity and compass, instead of their own choice; with slide a robot blocked on its side
# slides along what blocks it; with the brake a robot whose own velocity breaks a barrier
# pushes back against it; with agree a robot whose team has stood 1.5 s while it goes round
# takes the goal line's side, the same for all.
# defer 0.8 (and the floor of 0.1 in agents/gap_law.cpp), slide 0.5, brake 5 and agree 1.5 were picked on tuning
# seeds 1-20 of every family (avoidance_tuning.yaml); seeds 5001-5100 are the benchmark's
# held-out seeds (avoidance_benchmark.yaml, whose gap_compass/realistic rows are the same law
# without these options on the same courses), never run while these options were built or tuned.
#   carry sweep assets/sweeps/avoidance_defer.yaml --out out/defer   # 2400 runs; out/defer/table.md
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
    safety: {avoidance.gap: {lookahead: 4.5, heading_hold: 0.6},
             avoidance.safety: {enabled: true, margin: 0.1, rate: 1.0}}
    defer: {avoidance.gap: {lookahead: 4.5, heading_hold: 0.6, defer: 0.8}}
    defer_safety: {avoidance.gap: {lookahead: 4.5, heading_hold: 0.6, defer: 0.8},
                   avoidance.safety: {enabled: true, margin: 0.1, rate: 1.0}}
    defer_safety_slide: {avoidance.gap: {lookahead: 4.5, heading_hold: 0.6, defer: 0.8, slide: 0.5},
                         avoidance.safety: {enabled: true, margin: 0.1, rate: 1.0}}
    defer_safety_slide_brake: {avoidance.gap: {lookahead: 4.5, heading_hold: 0.6, defer: 0.8, slide: 0.5},
                               avoidance.safety: {enabled: true, margin: 0.1, rate: 1.0, brake: 5}}
    defer_safety_slide_brake_agree: {avoidance.gap: {lookahead: 4.5, heading_hold: 0.6, defer: 0.8, slide: 0.5, agree: 1.5},
                                     avoidance.safety: {enabled: true, margin: 0.1, rate: 1.0, brake: 5}}
seeds: {from: 5001, count: 100}
metrics: [obstacles.contacts, obstacles.min_clearance, goal.time, stalled]
success: ["goal.reached == true", "obstacles.contacts == 0"]
table:
  counts: {"with contact": "obstacles.contacts > 0", stalled: "stalled == true", diverged: "diverged == true",
           "welds broke": "welds_failed == true"}
  medians: [goal.time, obstacles.min_clearance]
