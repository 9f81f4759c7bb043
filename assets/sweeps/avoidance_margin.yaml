# The safety filter's margin at 0.2 m (picked on tuning seeds 61-160, avoidance_margin_tuning.yaml)
# with the map law of avoidance_restart.yaml, on both held-out sets, seeds 5001-5200: run once
# after 0.2 was picked. The same seeds at 0.1 m: avoidance_restart.yaml (5001-5100) and
# avoidance_restart_seeds2.yaml (5101-5200). docs/obstacles.md, "A wider margin".
#   carry sweep assets/sweeps/avoidance_margin.yaml --out out/margin   # 800 runs; out/margin/table.md
set:
  simulation.stop_on_stall: 30   # a team still for 30 s ends its run there: a stall
  avoidance.windup: none
  sensing: {rays: 72, range: 4.0, rate: 20, noise: 0.01, occlusion: true,
            heading: {enabled: true, noise_deg: 1.0, bias_deg: 2.0, drift_deg: 0.1}}
  avoidance.grasp_error: 0.05
  avoidance.safety: {enabled: true, margin: 0.2, rate: 1.0, brake: 5, brake_integral: 500, speed_limit: 2}
  avoidance.law: map
variants:
  family:
    sparse: {base: ../courses/clutter.yaml}
    dense: {base: ../courses/dense.yaml}
    traps: {base: ../courses/trap.yaml}
    passages: {base: ../courses/passage.yaml}
  option:
    map_margin0.2: {avoidance.map: {lookahead: 4.5, heading_hold: 0.6, defer: 0.8, slide: 0.5, agree: 1.5, progress: 10, restart: 15}}
seeds: {from: 5001, count: 200}
metrics: [obstacles.contacts, obstacles.min_clearance, goal.time, stalled]
success: ["goal.reached == true", "obstacles.contacts == 0"]
table:
  counts: {"with contact": "obstacles.contacts > 0", stalled: "stalled == true"}
  medians: [goal.time, obstacles.min_clearance]
