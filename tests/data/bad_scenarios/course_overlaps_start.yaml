# expect: course.obstacles[1] 5
course:
  obstacles:
    - {type: circle, center: [6.0, 0.0], radius: 0.5}
    - {type: box, center: [0.5, 0.2], size: [0.4, 0.4]}
