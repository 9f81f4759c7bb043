# The safety brake's integral on the tuning seeds (docs/obstacles.md, "The brake's integral,
# on the tuning seeds"): the map law as avoidance_map.yaml runs it (realistic sensor, defer,
# slide, agree, the safety filter with its brake 5) with avoidance.safety.brake_integral at 0
# (as shipped before), 15, 50, 150, 500 and 1500 N/m. Seeds 1-60 of every family: the seeds
# 500 was picked on (1-20 are those the map law was built on; 21-60 were added because 1-20
# hold one contact among 80 runs); the held-out figure is avoidance_brake_integral.yaml's.
#   carry sweep assets/sweeps/avoidance_brake_integral_tuning.yaml --out out/brake_integral_tuning   # 1440 runs
set:
  simulation.stop_on_stall: 30   # a team still for 30 s ends its run there: a stall
  avoidance.windup: none
  sensing: {rays: 72, range: 4.0, rate: 20, noise: 0.01, occlusion: true,
            heading: {enabled: true, noise_deg: 1.0, bias_deg: 2.0, drift_deg: 0.1}}
  avoidance.grasp_error: 0.05
  avoidance.safety: {enabled: true, margin: 0.1, rate: 1.0, brake: 5}
  avoidance.law: map
  avoidance.map: {lookahead: 4.5, heading_hold: 0.6, defer: 0.8, slide: 0.5, agree: 1.5}
variants:
  family:
    sparse: {base: ../courses/clutter.yaml}
    dense: {base: ../courses/dense.yaml}
    traps: {base: ../courses/trap.yaml}
    passages: {base: ../courses/passage.yaml}
  option:
    bi0: {avoidance.safety.brake_integral: 0}
    bi15: {avoidance.safety.brake_integral: 15}
    bi50: {avoidance.safety.brake_integral: 50}
    bi150: {avoidance.safety.brake_integral: 150}
    bi500: {avoidance.safety.brake_integral: 500}
    bi1500: {avoidance.safety.brake_integral: 1500}
seeds: {from: 1, count: 60}
metrics: [obstacles.contacts, obstacles.min_clearance, goal.time, stalled]
success: ["goal.reached == true", "obstacles.contacts == 0"]
table:
  counts: {"with contact": "obstacles.contacts > 0", stalled: "stalled == true"}
  medians: [goal.time, obstacles.min_clearance]
