# expect: course.obstacles[0].colour 4
course:
  obstacles:
    - {type: circle, center: [5, 0], radius: 0.5, colour: red}
