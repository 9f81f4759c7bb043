# The gap law's restart on held-out seeds (docs/obstacles.md, "Deferring robots that restart a
# standing team"): the map law of avoidance_progress.yaml (realistic sensor, defer, slide,
# agree, progress 10, the safety filter with its brake 5, brake_integral 500 and speed_limit 2)
# with avoidance.map.restart 15: a deferring robot whose team has stood 15 s stops following its
# (still) motion and acts on its own choice, learning again, until the team moves at half of
# v_des. 15 s was picked on tuning seeds 1-60 of every family (avoidance_restart_tuning.yaml);
# seeds 5001-5100 are the benchmark's held-out seeds, run once after it was picked. The map law
# without it on these seeds: avoidance_progress.yaml.
#   carry sweep assets/sweeps/avoidance_restart.yaml --out out/restart   # 400 runs; out/restart/table.md
set:
  simulation.stop_on_stall: 30   # a team still for 30 s ends its run there: a stall
  avoidance.windup: none
  sensing: {rays: 72, range: 4.0, rate: 20, noise: 0.01, occlusion: true,
            heading: {enabled: true, noise_deg: 1.0, bias_deg: 2.0, drift_deg: 0.1}}
  avoidance.grasp_error: 0.05
  avoidance.safety: {enabled: true, margin: 0.1, rate: 1.0, brake: 5, brake_integral: 500, speed_limit: 2}
  avoidance.law: map
variants:
  family:
    sparse: {base: ../courses/clutter.yaml}
    dense: {base: ../courses/dense.yaml}
    traps: {base: ../courses/trap.yaml}
    passages: {base: ../courses/passage.yaml}
  option:
    map_restart: {avoidance.map: {lookahead: 4.5, heading_hold: 0.6, defer: 0.8, slide: 0.5, agree: 1.5, progress: 10, restart: 15}}
seeds: {from: 5001, count: 100}
metrics: [obstacles.contacts, obstacles.min_clearance, goal.time, stalled]
success: ["goal.reached == true", "obstacles.contacts == 0"]
table:
  counts: {"with contact": "obstacles.contacts > 0", stalled: "stalled == true"}
  medians: [goal.time, obstacles.min_clearance]
