# expect: avoidance.law 6
name: bad_law
payload: {size: [2.0, 0.8944], mass: 1.0, inertia: 0.4}
robots: {mass: 0.05, radius: 0.04}
avoidance:
  law: vortexx
