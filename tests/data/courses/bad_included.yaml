# A course file with an unknown key on line 4, included by a scenario.
obstacles:
  - {type: circle, center: [5, 0], radius: 0.5}
  - {type: box, center: [8, 0], size: [0.5, 0.5], spin: 3}
