# expect: course.obstacles[0].type 4
course:
  obstacles:
    - {type: triangle, center: [5, 0]}
