# The projection of each robot's Coulomb estimate on tuning seeds (docs/obstacles.md, "A bound
# on the estimates"): the map law as avoidance_speed_limit.yaml runs it (realistic sensor, defer,
# slide, agree, the safety filter with its brake 5, brake_integral 500 and speed_limit 2) with
# controller.coulomb_bound off (as shipped before), 0.5 and 1.5 N: a robot whose team stands
# against something can no longer wind its estimate up to several newtons and push the team
# into what it stands against. The team's Coulomb friction is 1.28 N, 0.21 N a robot if shared
# evenly. Seeds 1-160 of every family (1-60 are those the safety keys were picked on, 61-160
# hold the contacts that were traced); the held-out figure is avoidance_coulomb_bound.yaml's.
#   carry sweep assets/sweeps/avoidance_coulomb_bound_tuning.yaml --out out/coulomb_bound_tuning   # 1920 runs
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
  bound:
    off: {controller.coulomb_bound: 0}
    b0.5: {controller.coulomb_bound: 0.5}
    b1.5: {controller.coulomb_bound: 1.5}
seeds: {from: 1, count: 160}
metrics: [obstacles.contacts, obstacles.min_clearance, goal.time, stalled]
success: ["goal.reached == true", "obstacles.contacts == 0"]
table:
  counts: {"with contact": "obstacles.contacts > 0", stalled: "stalled == true"}
  medians: [goal.time, obstacles.min_clearance]
