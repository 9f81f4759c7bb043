# expect: course.obstacles[0].size[1] 4
course:
  obstacles:
    - {type: box, center: [5, 0], size: [0.5, -1.0]}
