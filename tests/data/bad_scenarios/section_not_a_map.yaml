# expect: floor 2
floor: 0.1
