# paper_n6 with real robots' imperfections: every velocity reading has Gaussian noise,
# a bias, a resolution and a delay, and every motor is capped. Each robot's noise comes
# from its own stream of the seed. Remove a key to remove that imperfection.
name: imperfect_robots
description: paper_n6 with noisy, biased, quantized, delayed velocity readings and capped motors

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
  velocity_sensor:
    noise: 0.005          # sigma per axis [m/s]
    bias: [0.001, 0.0]    # [m/s], world frame
    quantization: 0.001   # the reading's step [m/s]
    delay: 5              # control ticks (here 10 ms)
  # |u_i| at most this [N]. The friction needs mu_f m g / 6 = 0.21 N each; below
  # 1.28 N / 6 in all the team cannot move, and the summary says "stalled".
  max_force: 0.4

floor: {mu_f: 0.1, mu_v: 0.3}
controller: {kind: composite, k: 0.2, k_i: 0.01, gamma: 0.6, lambda: 1.0}
task: {v_des: 0.1, heading_deg: 30}
simulation: {dt: 0.002, duration: 300, seed: 1}
