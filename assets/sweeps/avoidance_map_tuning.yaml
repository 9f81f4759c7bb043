# The map law's `stand` on the tuning seeds (docs/obstacles.md, "A map of what each robot has
# seen"): the compass gap law with defer, slide, agree and the filter's brake (the best row of
# avoidance_defer.yaml), and the map law with the same keys planning whenever the way home
# meets a remembered obstacle (stand 0) or once the team has stood 3, 5 or 8 s. Seeds 1-20 of
# every family: the seeds the map law was built and picked on (stand 3 s); the held-out
# figure is avoidance_map.yaml's (seeds 5001-5100).
#   carry sweep assets/sweeps/avoidance_map_tuning.yaml --out out/map_tuning   # 400 runs; out/map_tuning/table.md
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
    map_stand0: {avoidance.law: map, avoidance.map: {lookahead: 4.5, heading_hold: 0.6, defer: 0.8, slide: 0.5, agree: 1.5, stand: 0}}
    map_stand3: {avoidance.law: map, avoidance.map: {lookahead: 4.5, heading_hold: 0.6, defer: 0.8, slide: 0.5, agree: 1.5, stand: 3}}
    map_stand5: {avoidance.law: map, avoidance.map: {lookahead: 4.5, heading_hold: 0.6, defer: 0.8, slide: 0.5, agree: 1.5, stand: 5}}
    map_stand8: {avoidance.law: map, avoidance.map: {lookahead: 4.5, heading_hold: 0.6, defer: 0.8, slide: 0.5, agree: 1.5, stand: 8}}
seeds: {from: 1, count: 20}
metrics: [obstacles.contacts, obstacles.min_clearance, goal.time, stalled]
success: ["goal.reached == true", "obstacles.contacts == 0"]
table:
  counts: {"with contact": "obstacles.contacts > 0", stalled: "stalled == true"}
  medians: [goal.time, obstacles.min_clearance]
