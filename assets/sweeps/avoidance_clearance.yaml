# The gap law's clearance and the safety filter's margin with `defer`, on tuning seeds 1-20
# of every family (docs/obstacles.md, "Deferring to the robots that see"): does a footprint
# grown by less than 0.15 m (as gap_defer.yaml, the gap course through its opening) leave
# fewer stalls? The compass gap law with the realistic sensor, defer 0.8, in the safety
# filter; defer_safety is avoidance_defer.yaml's option of that name.
#   carry sweep assets/sweeps/avoidance_clearance.yaml --out out/clearance   # 400 runs; out/clearance/table.md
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
    defer_safety: {avoidance.gap: {lookahead: 4.5, heading_hold: 0.6, defer: 0.8},
                   avoidance.safety: {enabled: true, margin: 0.1, rate: 1.0}}
    cl10: {avoidance.gap: {lookahead: 4.5, heading_hold: 0.6, defer: 0.8, clearance: 0.1},
           avoidance.safety: {enabled: true, margin: 0.1, rate: 1.0}}
    cl05: {avoidance.gap: {lookahead: 4.5, heading_hold: 0.6, defer: 0.8, clearance: 0.05},
           avoidance.safety: {enabled: true, margin: 0.1, rate: 1.0}}
    cl10_m05: {avoidance.gap: {lookahead: 4.5, heading_hold: 0.6, defer: 0.8, clearance: 0.1},
           avoidance.safety: {enabled: true, margin: 0.05, rate: 1.0}}
    cl05_m05: {avoidance.gap: {lookahead: 4.5, heading_hold: 0.6, defer: 0.8, clearance: 0.05},
           avoidance.safety: {enabled: true, margin: 0.05, rate: 1.0}}
seeds: {from: 1, count: 20}
metrics: [obstacles.contacts, obstacles.min_clearance, goal.time, stalled]
success: ["goal.reached == true", "obstacles.contacts == 0"]
table:
  counts: {"with contact": "obstacles.contacts > 0", stalled: "stalled == true"}
  medians: [goal.time, obstacles.min_clearance]
