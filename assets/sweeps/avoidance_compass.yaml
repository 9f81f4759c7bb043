# Local avoidance benchmark, the gap law with each robot's compass (avoidance.gap.heading_hold:
# the team held at its starting angle, the footprint placed at the angle it has, the
# centre's goal-line offset, the other side when blocked), on seeded clutter at the
# shipped density (12 obstacles) and the dense one (25). Two sensors: 72 rays over 4 m
# and 144 rays over 8 m; each with the hold rate and lookahead picked on tuning seeds 1-40.
# Seeds 2001-2100 were never run while tuning (nor were they used by earlier benchmarks).
# Success = goal reached with no contact within the 400 s duration.
#   carry sweep assets/sweeps/avoidance_compass.yaml --out out/avoidance_compass   # 400 runs, 45 min on 2 cores
base: ../courses/clutter.yaml
set:
  avoidance.law: gap
  avoidance.gap.lookahead: 4.5
grid:
  course.generators.0.count: [12, 25]
zip:
  sensing.range: [4.0, 8.0]
  sensing.rays: [72, 144]
  avoidance.gap.heading_hold: [0.6, 0.3]
seeds: {from: 2001, count: 100}
metrics: [obstacles.contacts, obstacles.min_clearance, goal.time, max_drift, max_rotation]
success: ["goal.reached == true", "obstacles.contacts == 0"]
