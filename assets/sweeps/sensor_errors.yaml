# A real sensor's errors one at a time, then together: the gap law with each robot's compass
# (heading_hold 0.6, lookahead 4.5 as tuned on clutter seeds 1-40) on the dense family
# (25 obstacles), 72 rays over 4 m. Rows: ideal (seeing through the team); range noise
# 1 cm; 20 Hz scans; compass noise 1 deg; compass bias spread 2 deg; grasp error 5 %;
# occlusion by the team alone; all of them but occlusion, with a compass drift of
# 0.1 deg/sqrt(s); all of them (the "realistic" sensor of docs/obstacles.md). Seeds
# 3001-3020 were never used for tuning (nor by the benchmark, 5001-5100). Which error costs
# what, 20 seeds a row:
#   carry sweep assets/sweeps/sensor_errors.yaml --out out/sensor_errors   # 180 runs
base: ../courses/dense.yaml
set:   # the ideal ring: 72 rays over 4 m, exact, through the team, every tick; exact compass and grasp
  sensing: {rays: 72, range: 4.0, noise: 0.0, rate: 0, occlusion: false,
            heading: {enabled: true, noise_deg: 0.0, bias_deg: 0.0, drift_deg: 0.0}}
  avoidance.grasp_error: 0.0
  avoidance.law: gap
  avoidance.windup: none
  avoidance.gap: {lookahead: 4.5, heading_hold: 0.6}
  simulation.stop_on_stall: 30
variants:
  sensor:
    ideal: {}
    range noise 1 cm: {sensing.noise: 0.01}
    20 Hz scans: {sensing.rate: 20}
    compass noise 1 deg: {sensing.heading.noise_deg: 1}
    compass bias 2 deg: {sensing.heading.bias_deg: 2}
    grasp error 5 %: {avoidance.grasp_error: 0.05}
    occlusion: {sensing.occlusion: true}
    # a map replaces the whole block: every key of the sensor is given
    all but occlusion: {sensing: {rays: 72, range: 4.0, noise: 0.01, rate: 20, occlusion: false,
                                  heading: {enabled: true, noise_deg: 1, bias_deg: 2, drift_deg: 0.1}},
                        avoidance.grasp_error: 0.05}
    realistic: {sensing: {rays: 72, range: 4.0, noise: 0.01, rate: 20, occlusion: true,
                          heading: {enabled: true, noise_deg: 1, bias_deg: 2, drift_deg: 0.1}},
                avoidance.grasp_error: 0.05}
seeds: {from: 3001, count: 20}
metrics: [obstacles.contacts, obstacles.min_clearance, goal.time, stalled]
success: ["goal.reached == true", "obstacles.contacts == 0"]
table:
  counts: {"with contact": "obstacles.contacts > 0", stalled: "stalled == true"}
  medians: [goal.time, obstacles.min_clearance]
