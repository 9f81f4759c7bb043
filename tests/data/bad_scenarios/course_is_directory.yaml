# expect: course 2
course: .
