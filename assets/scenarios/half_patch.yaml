# A payload with its left half (seen along its motion) on sticky floor: the support
# points there carry mu_f = 0.3 against the floor's 0.1, so the Coulomb force acts at
# a friction centroid left of the centre of mass and turns the payload to the left
# (counter-clockwise). The robots, each tracking only its own velocity, hold the
# speed; the moment turns the payload until their forces' moments balance it.
name: half_patch
description: the left half of the payload on a patch of three times mu_f

payload:
  size: [2.0, 0.8944]
  mass: 1.0
  inertia: 0.4

robots:
  mass: 0.05
  radius: 0.04
  count: 6
  placement: even

floor:
  mu_f: 0.1
  mu_v: 0.3
  patches:
    # y > 0 along the whole way: the payload's left half (its centre is at y = 0).
    - {type: box, center: [25, 5], size: [60, 10], mu_f: 0.3}

controller: {kind: composite, k: 0.2, k_i: 0.01, gamma: 0.6, lambda: 1.0}
task: {v_des: 0.1, heading_deg: 0}
simulation: {dt: 0.002, duration: 300, seed: 1}
