# expect: course.generators[0].density 7
name: density_huge
course:
  generators:
    - type: clutter
      region: {min: [4.0, -4.0], max: [22.0, 4.0]}
      density: 1e300
