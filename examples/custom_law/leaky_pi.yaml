# paper_n6's team with the user's leaky PI law (leaky_pi_law.cpp): stiff gains, as a
# PI law must carry the whole friction with its integral.
name: leaky_pi
robots: {count: 6, placement: even}
controller:
  kind: leaky_pi
  k: 0.5
  k_i: 2.0
  leak_rate: 0.01  # the integral's leak [1/s], a key the law declares
task: {v_des: 0.1, heading_deg: 30}
simulation: {dt: 0.002, duration: 120}
