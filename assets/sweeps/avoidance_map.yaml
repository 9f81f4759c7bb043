# The map law on held-out seeds (docs/obstacles.md, "A map of what each robot has seen, on
# held-out seeds"): the compass gap law with the realistic sensor as avoidance_defer.yaml's
# best row runs it (defer, slide, agree, in the safety filter with its brake), and the map law
# with the same keys: once the team has stood 3 s, each robot plans its way round what it has
# remembered (A* in its own grid, from its own odometry and compass), and defers by how much of
# that way it has seen. The map law's defaults (stand 3 s, pursuit 1.5 m, margin 0.05 m) were
# picked on tuning seeds 1-20 of every family (avoidance_map_tuning.yaml); seeds 5001-5100 are
# the benchmark's held-out seeds, never run while the map law was built or tuned.
#   carry sweep assets/sweeps/avoidance_map.yaml --out out/map   # 800 runs; out/map/table.md
set:
  simulation.stop_on_stall: 30   # a team still for 30 s ends its run there: a stall
  avoidance.windup: none
  sensing: {rays: 72, range: 4.0, rate: 20, noise: 0.01, occlusion: true,
            heading: {enabled: true, noise_deg: 1.0, bias_deg: 2.0, drift_deg: 0.1}}
  avoidance.grasp_error: 0.05
  avoidance.safety: {enabled: true, margin: 0.1, rate: 1.0, brake: 5}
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
