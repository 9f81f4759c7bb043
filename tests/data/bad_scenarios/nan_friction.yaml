# expect: floor.mu_f 3
floor:
  mu_f: .nan
