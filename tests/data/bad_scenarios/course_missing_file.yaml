# expect: course 2
course: no_such_course.yaml
