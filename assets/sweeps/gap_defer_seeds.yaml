# The gap course through its opening (assets/courses/gap_defer.yaml: the compass gap law with
# `defer` in the safety filter, the footprint grown by 5 cm, the realistic sensor) on noise
# seeds 1-20: how often the team goes through the opening (success: the goal reached with
# no contact and never more than 1 m off the goal line; round the wall's ends it goes more
# than 5.6 m off it), round the ends, or stops. gap_defer.yaml ships seed 1, picked by
# looking at these runs (README, docs/obstacles.md).
#   carry sweep assets/sweeps/gap_defer_seeds.yaml --out out/gap_defer_seeds   # 9 runs; table.md
base: ../courses/gap_defer.yaml
seeds: {from: 1, count: 20}
metrics: [goal.time, obstacles.contacts, obstacles.min_clearance, max_drift]
success: ["goal.reached == true", "obstacles.contacts == 0", "max_drift < 1.0"]
table:
  counts: {"reached": "goal.reached == true", "round the ends": "max_drift > 5.0",
           "with contact": "obstacles.contacts > 0"}
  medians: [max_drift]
