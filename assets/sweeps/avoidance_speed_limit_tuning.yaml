# The safety brake's speed limit on the tuning seeds (docs/obstacles.md, "A speed limit in the
# brake"): the map law as avoidance_brake_integral.yaml runs it (realistic sensor, defer, slide,
# agree, the safety filter with its brake 5 and brake_integral 500) with
# avoidance.safety.speed_limit off (as shipped before), 1.5, 2 and 3 times v_des: the part of a
# robot's own velocity beyond it is braked like a breach, against the bursts of a team whose
# estimates wound up while it stood. Seeds 1-60 of every family: the seeds the limit was picked
# on; the held-out figure is avoidance_speed_limit.yaml's.
#   carry sweep assets/sweeps/avoidance_speed_limit_tuning.yaml --out out/speed_limit_tuning   # 960 runs
set:
  simulation.stop_on_stall: 30   # a team still for 30 s ends its run there: a stall
  avoidance.windup: none
  sensing: {rays: 72, range: 4.0, rate: 20, noise: 0.01, occlusion: true,
            heading: {enabled: true, noise_deg: 1.0, bias_deg: 2.0, drift_deg: 0.1}}
  avoidance.grasp_error: 0.05
  avoidance.safety: {enabled: true, margin: 0.1, rate: 1.0, brake: 5, brake_integral: 500}
  avoidance.law: map
  avoidance.map: {lookahead: 4.5, heading_hold: 0.6, defer: 0.8, slide: 0.5, agree: 1.5}
variants:
  family:
    sparse: {base: ../courses/clutter.yaml}
    dense: {base: ../courses/dense.yaml}
    traps: {base: ../courses/trap.yaml}
    passages: {base: ../courses/passage.yaml}
  limit:
    off: {avoidance.safety.speed_limit: 0}
    x1.5: {avoidance.safety.speed_limit: 1.5}
    x2: {avoidance.safety.speed_limit: 2}
    x3: {avoidance.safety.speed_limit: 3}
seeds: {from: 1, count: 60}
metrics: [obstacles.contacts, obstacles.min_clearance, goal.time, stalled]
success: ["goal.reached == true", "obstacles.contacts == 0"]
table:
  counts: {"with contact": "obstacles.contacts > 0", stalled: "stalled == true"}
  medians: [goal.time, obstacles.min_clearance]
