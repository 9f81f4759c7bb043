# expect: course.generators[0] 4
course:
  generators:
    - type: clutter
      count: 50
      region: {min: [-2, -2], max: [2, 2]}
      keep_out: [{center: [0, 0], radius: 10}]
