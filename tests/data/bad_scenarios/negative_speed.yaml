# expect: task.v_des 3
task:
  v_des: -0.1
