# expect: course.obstacles[0].radius 4
course:
  obstacles:
    - {type: circle, center: [5, 0], radius: -0.5}
