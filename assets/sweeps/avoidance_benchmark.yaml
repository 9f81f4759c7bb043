# The local-avoidance benchmark (docs/obstacles.md, "The benchmark"): every registered
# avoidance law on the four families of seeded courses, each with two sensors.
#
# Families: the course files, the seed drawing each course (sparse: clutter.yaml's 12
# obstacles; dense: 25; traps: concave U- and L-shaped obstacles across the line, open
# towards the team; passages: walls across the line, each with one opening of 1.3 to 2
# footprint widths).
# Laws: firas and vortex with clutter.yaml's gains (windup freeze); gap without a compass
# (heading_hold 0) and with each robot's own compass (heading_hold 0.6); lookahead 4.5 m and
# the hold rate were picked on clutter tuning seeds 1-40 with 72 rays over 4 m; escape (the
# compass gap law that backs out of traps) at its defaults, picked on seeds 1-20 of the trap
# and passage families (avoidance_tuning.yaml).
# Sensors: "realistic", the sensor a robot has: an occluded 72-ray ring over 4 m at 20 Hz,
# 1 cm range noise, a compass with 1 deg noise, 2 deg bias spread and 0.1 deg/sqrt(s)
# drift, each robot's grasp known to 5 %; "ideal", the ring of the earlier benchmarks: 144
# rays over 8 m seen through the team, exact, with the exact compass and grasp, read at the
# same 20 Hz (a rate alone changed nothing: sensor_errors.yaml).
# Seeds 5001-5100 are held out: never run while the laws or gains were tuned (tuning:
# clutter seeds 1-40, and seeds 1-20 of every family for the options of avoidance_tuning.yaml;
# earlier benchmarks used 1001-1100 and 2001-2100, sensor_errors.yaml 3001-3020). Seeds
# 5001-5003 were watched once, after an earlier run of this benchmark, to find why FIRAS and
# vortex diverged (the self filter's fix came of it; no gain was picked on them).
# Success = the goal reached within 400 s without touching an obstacle. A team still (under
# 10 % of v_des) for 30 s ends its run there, counted as stalled.
#   carry sweep assets/sweeps/avoidance_benchmark.yaml --out out/benchmark   # 4000 runs; table: out/benchmark/table.md
set:
  simulation.stop_on_stall: 30   # a team still for 30 s ends its run there: a stall
variants:
  family:
    sparse: {base: ../courses/clutter.yaml}
    dense: {base: ../courses/dense.yaml}
    traps: {base: ../courses/trap.yaml}
    passages: {base: ../courses/passage.yaml}
  law:
    firas: {avoidance.law: firas, avoidance.windup: freeze, avoidance.firas: {gain: 1.0, influence: 1.5, max_force: 0}}
    vortex: {avoidance.law: vortex, avoidance.windup: freeze, avoidance.vortex: {gain: 1.0, influence: 1.5, max_force: 0}}
    gap: {avoidance.law: gap, avoidance.windup: none, avoidance.gap: {lookahead: 4.5, heading_hold: 0.0}}
    gap_compass: {avoidance.law: gap, avoidance.windup: none, avoidance.gap: {lookahead: 4.5, heading_hold: 0.6}}
    escape: {avoidance.law: escape, avoidance.windup: none, avoidance.escape: {lookahead: 4.5, heading_hold: 0.6}}
  sensor:
    realistic:
      sensing: {rays: 72, range: 4.0, rate: 20, noise: 0.01, occlusion: true,
                heading: {enabled: true, noise_deg: 1.0, bias_deg: 2.0, drift_deg: 0.1}}
      avoidance.grasp_error: 0.05
    ideal:
      sensing: {rays: 144, range: 8.0, rate: 20, noise: 0.0, occlusion: false,
                heading: {enabled: true, noise_deg: 0.0, bias_deg: 0.0, drift_deg: 0.0}}
      avoidance.grasp_error: 0.0
seeds: {from: 5001, count: 100}
metrics: [obstacles.contacts, obstacles.min_clearance, goal.time, stalled]
success: ["goal.reached == true", "obstacles.contacts == 0"]
table:
  counts: {"with contact": "obstacles.contacts > 0", stalled: "stalled == true", diverged: "diverged == true",
           "welds broke": "welds_failed == true"}
  medians: [goal.time, obstacles.min_clearance]
