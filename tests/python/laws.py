# Laws written in Python for the tests and the benchmark: the paper's PI controller
# (eq. 3 with the estimates held at zero), operation for operation as the C++ "pi" law
# computes it, and the FIRAS repulsive term, ray by ray as the C++ "firas" law adds it.
import math

import numpy as np

import carry


class PythonPI(carry.ControlLaw):
    """eq. (3) without adaptation: u_i = -k s_i - k_i int s_i, s_i = x_i' - v_des d."""

    params = [carry.Param("k", 0.2, "N s/m", "> 0", "proportional gain"),
              carry.Param("k_i", 0.01, "N/m", ">= 0", "integral gain")]

    def __init__(self, params):
        super().__init__(params)
        self.integral = np.zeros(2)
        self.s_prev = None

    def act(self, m, target, hold):
        s = m.velocity - target
        if self.s_prev is not None and not hold:
            self.integral = self.integral + 0.5 * m.dt * (self.s_prev + s)  # trapezoidal, as the C++ law
        self.s_prev = s
        return -self.p["k"] * s - self.p["k_i"] * self.integral


class SharedPI(PythonPI):
    """Wrong on purpose: its integral is the class's, one for the whole team."""

    team_integral = np.zeros(2)

    def act(self, m, target, hold):
        s = m.velocity - target
        SharedPI.team_integral = SharedPI.team_integral + m.dt * s
        return -self.p["k"] * s - self.p["k_i"] * SharedPI.team_integral


class PythonFiras(carry.AvoidanceLaw):
    """The FIRAS repulsive term (agents/repulsive_term.cpp), ray by ray in the C++ law's order."""

    params = [carry.Param("gain", 0.02, "N m^2", "> 0", "eta of the FIRAS potential"),
              carry.Param("influence", 0.8, "m", "> 0", "rho_0", within_sensing=True),
              carry.Param("max_force", 0.0, "N", ">= 0", "cap; 0 for none")]

    def act(self, inp):
        gain, influence = self.p["gain"], self.p["influence"]
        fx = fy = 0.0
        near = False
        dirs, dist, hit = inp.range_directions.tolist(), inp.range_distances.tolist(), inp.range_hits.tolist()
        for (dx, dy), d, h in zip(dirs, dist, hit):
            if not h or d > influence:
                continue
            near = True
            rho = max(d, 1e-3)
            mag = gain * (1.0 / rho - 1.0 / influence) / (rho * rho)
            fx -= mag * dx
            fy -= mag * dy
        if dirs:
            fx /= len(dirs)
            fy /= len(dirs)
        norm = math.sqrt(fx * fx + fy * fy)
        if self.p["max_force"] > 0 and norm > self.p["max_force"]:
            fx, fy = fx * (self.p["max_force"] / norm), fy * (self.p["max_force"] / norm)
        return carry.AvoidanceCommand(target_velocity=inp.target_velocity, force=(fx, fy), near=near,
                                      mode=1 if near else 0)

    def mode_name(self, mode):
        return "repel" if mode else "free"


def register():
    carry.register_control_law("python_pi", PythonPI)
    carry.register_control_law("shared_pi", SharedPI)
    carry.register_avoidance_law("python_firas", PythonFiras)
