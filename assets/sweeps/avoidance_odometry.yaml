# The gap and map laws with a velocity sensor that is not exact (docs/obstacles.md, "Odometry
# from a real velocity sensor, on held-out seeds"): avoidance_map.yaml's two options, the
# same realistic ring, compass and grasps, and each robot's velocity read with 5 mm/s of noise
# per axis and its own scale factor error (2 %, and 5 % for the map law): every robot's
# odometry, which places its goal lines, its way home and the map law's grid, is stretched by
# its own factor. Nothing was tuned with these errors; seeds 5001-5100 are the benchmark's
# held-out seeds, and the exact-velocity rows to compare with are avoidance_map.yaml's.
#   carry sweep assets/sweeps/avoidance_odometry.yaml --out out/odometry   # 1200 runs; out/odometry/table.md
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
    gap_v2: {avoidance.law: gap, avoidance.gap: {lookahead: 4.5, heading_hold: 0.6, defer: 0.8, slide: 0.5, agree: 1.5},
             robots.velocity_sensor: {noise: 0.005, scale_error: 0.02}}
    map_v2: {avoidance.law: map, avoidance.map: {lookahead: 4.5, heading_hold: 0.6, defer: 0.8, slide: 0.5, agree: 1.5},
             robots.velocity_sensor: {noise: 0.005, scale_error: 0.02}}
    map_v5: {avoidance.law: map, avoidance.map: {lookahead: 4.5, heading_hold: 0.6, defer: 0.8, slide: 0.5, agree: 1.5},
             robots.velocity_sensor: {noise: 0.005, scale_error: 0.05}}
seeds: {from: 5001, count: 100}
metrics: [obstacles.contacts, obstacles.min_clearance, goal.time, stalled]
success: ["goal.reached == true", "obstacles.contacts == 0"]
table:
  counts: {"with contact": "obstacles.contacts > 0", stalled: "stalled == true"}
  medians: [goal.time, obstacles.min_clearance]
