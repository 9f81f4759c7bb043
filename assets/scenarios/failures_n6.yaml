# paper_n6 with two of its six robots failing at t = 100 s: they stop pushing but stay
# welded, so the other four carry their mass and must make up their share of the
# friction (the composite law's estimates re-adapt). Other modes: constant (pushes a
# fixed force) and detach (lets go; the payload carries on without its mass).
name: failures_n6
description: paper_n6 with robots 2 and 5 stopped at t = 100 s

payload:
  size: [2.0, 0.8944]
  mass: 1.0
  inertia: 0.4

robots:
  mass: 0.05
  radius: 0.04
  attach:
    - [-0.55, -0.4472]
    - [ 0.35, -0.4472]
    - [ 1.0,   0.10]
    - [ 0.60,  0.4472]
    - [-0.30,  0.4472]
    - [-1.0,   0.05]
  failures:
    # robots are numbered 1 to N as in the telemetry; `count: 2` instead of
    # `robots:` draws them from the seed
    - {robots: [2, 5], time: 100, mode: stop}

floor: {mu_f: 0.1, mu_v: 0.3}
controller: {kind: composite, k: 0.2, k_i: 0.01, gamma: 0.6, lambda: 1.0}
task: {v_des: 0.1, heading_deg: 30}
simulation: {dt: 0.002, duration: 300, seed: 1}
