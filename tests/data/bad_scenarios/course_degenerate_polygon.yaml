# expect: course.obstacles[0] 4
course:
  obstacles:
    - {type: polygon, vertices: [[5, 0], [6, 0], [7, 0]]}
