#!/usr/bin/python3
"""A local avoidance law written in Python, registered by name and run on the Fig. 9
course (assets/courses/fig9.yaml) with an annotated MP4, beside the same law in C++.

The law is the FIRAS repulsive term the paper proposes (its Fig. 9), in NumPy: each robot
pushes away from every hit of its own scan within `influence`, with the force
gain (1/rho - 1/rho_0) / rho^2 along the ray, averaged over the rays. It reads only its
own ranges. (tests/python/laws.py has the same law ray by ray, which reproduces the C++
law's run bit for bit; the vectorized sum here adds in another order.)

    PYTHONPATH=build/python /usr/bin/python3 examples/python/avoidance_law.py [OUT_DIR] [SECONDS]
"""
import sys

import numpy as np

import carry


class NumpyFiras(carry.AvoidanceLaw):
    params = [carry.Param("gain", 0.02, "N m^2", "> 0", "eta of the FIRAS potential"),
              carry.Param("influence", 0.8, "m", "> 0", "rho_0: hits farther than this push nothing",
                          within_sensing=True)]

    def act(self, inp):
        near = inp.range_hits & (inp.range_distances <= self.p["influence"])
        if not near.any():
            return carry.AvoidanceCommand(target_velocity=inp.target_velocity)
        rho = np.maximum(inp.range_distances[near], 1e-3)
        push = self.p["gain"] * (1.0 / rho - 1.0 / self.p["influence"]) / rho**2
        force = -(push[:, None] * inp.range_directions[near]).sum(axis=0) / len(inp.range_distances)
        return carry.AvoidanceCommand(target_velocity=inp.target_velocity, force=force, near=True, mode=1)

    def mode_name(self, mode):
        return "repel" if mode else "free"


carry.register_avoidance_law("numpy_firas", NumpyFiras)
problems = carry.check_law("composite", "numpy_firas")  # the check every C++ law passes
assert problems == "", problems

out = sys.argv[1] if len(sys.argv) > 1 else "out/numpy_firas"
seconds = float(sys.argv[2]) if len(sys.argv) > 2 else 300.0
for law in ("numpy_firas", "firas"):
    sc = carry.load("assets/courses/fig9.yaml", set={"simulation.duration": seconds, "avoidance.law": law,
                                                     f"avoidance.{law}": {"gain": 1.0, "influence": 1.5}})
    video = f"{out}/{law}.mp4" if law == "numpy_firas" else None
    res = carry.run(sc, out=f"{out}/{law}", video=video, force=True)
    s = res.summary
    goal = f"goal at {s['goal']['time']:.1f} s" if s["goal"]["time"] else "goal not reached"
    print(f"{law:12s} {goal}, {s['obstacles']['contacts']} contacts, min clearance "
          f"{s['obstacles']['min_clearance']:.3f} m, final drift {s['final_drift']:.3f} m, "
          f"{s['wall_seconds']:.1f} s of wall time" + (f"; wrote {res.video_path}" if video else ""))
