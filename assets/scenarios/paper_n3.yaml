# The paper's first simulation (Section V, Figs. 3-5): N = 3 robots,
# composite adaptive controller, Coulomb and viscous floor friction.
name: paper_n3
description: Farivarnejad & Berman, Section V, N = 3

payload:
  # A homogeneous rectangle with I_o = m_o (w^2 + h^2) / 12 = 0.4 kg m^2.
  size: [2.0, 0.8944]   # m
  mass: 1.0             # m_o, kg
  inertia: 0.4          # I_o, kg m^2
  position: [0.0, 0.0]
  angle: 0.0

robots:
  mass: 0.05            # m_r, kg
  radius: 0.04          # m
  # The paper does not give its placements. Ours: three robots on the left
  # half (left end, top and bottom edges), so their forces act off the
  # system's centre of mass and the payload turns and drifts as in the
  # paper's Fig. 3-4 (payload frame, m; perimeter runs counter-clockwise).
  attach:
    - [-1.0,   0.0]
    - [ 0.0,   0.4472]
    - [-0.20, -0.4472]

floor:
  mu_f: 0.1             # Coulomb coefficient
  mu_v: 0.3             # viscous coefficient, N s/m
  g: 9.81

controller:
  kind: composite       # eq. (3) with eqs. (17)-(22)
  k: 0.2
  k_i: 0.01
  gamma: 0.6            # Gamma = 0.6 I
  lambda: 1.0           # 1/(s + lambda) filter; not given in the paper

task:
  v_des: 0.1            # m/s
  heading_deg: 30       # gamma = pi/6

simulation:
  dt: 0.002             # s
  duration: 300         # s
  seed: 1
