# expect: task.heading_deg 4
task:
  heading: 0.5
  heading_deg: 30
