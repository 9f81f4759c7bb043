#!/usr/bin/python3
"""Steps paper_n6 from Python, reads its state every 0.5 s through an observer, and
plots the speed of the system's centre of mass and each robot's Coulomb estimate
(eq. 21) against time.

    PYTHONPATH=build/python /usr/bin/python3 examples/python/step_and_plot.py [OUT.png] [SECONDS]
"""
import sys

import matplotlib
matplotlib.use("Agg")
import matplotlib.pyplot as plt
import numpy as np

import carry

out = sys.argv[1] if len(sys.argv) > 1 else "step_and_plot.png"
seconds = float(sys.argv[2]) if len(sys.argv) > 2 else 120.0

sc = carry.load("assets/scenarios/paper_n6.yaml", set={"simulation.duration": seconds})
sim = carry.Simulation(sc)
times, speeds, coulomb = [], [], []


def record(state):
    times.append(state.time)
    speeds.append(np.linalg.norm(state.com_velocity))
    coulomb.append(np.linalg.norm(state.estimates[:, 1:3], axis=1))  # |a_if^| per robot


sim.observe(record, every=round(0.5 / sc.dt))
sim.run()

summary = sim.summary()
fig, (a, b) = plt.subplots(2, 1, sharex=True, figsize=(7, 5))
a.plot(times, speeds)
a.axhline(sc.to_dict()["task"]["v_des"], color="grey", linestyle="--", label="v_des")
a.set_ylabel("speed [m/s]")
a.legend()
b.plot(times, np.array(coulomb))
b.axhline(summary["estimates"]["coulomb_true"] / sc.robots, color="grey", linestyle="--",
          label="mu_f m g / N")
b.set_ylabel("|a_if^| [N]")
b.set_xlabel("t [s]")
b.legend()
fig.suptitle(f"paper_n6 from Python: final speed {summary['final_speed']:.4f} m/s, "
             f"drift {summary['final_drift']:.3f} m")
fig.tight_layout()
fig.savefig(out, dpi=120)
print(f"wrote {out}: {len(times)} states, final speed {summary['final_speed']:.4f} m/s")
