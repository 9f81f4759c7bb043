#!/usr/bin/python3
"""Benchmark: carry from Python (issue 27, docs/python.md). Best of five (1, 2) or three (3):

  1. sim.step(150000) of paper_n6 (its 300 s) against `carry run`'s simulation time (the
     summary's wall_seconds: the same loop, observers and telemetry, written to a file);
  2. the same with sim.state read every 50 steps, with five of its arrays, against without;
     and what such a read is made of: step(50) alone, sim.state alone, the arrays;
  3. the cost per robot and control tick of a law written in Python against the same law
     in C++: the PI law of tests/python/laws.py on paper_n6 (30 s) and the FIRAS term
     ray by ray on the Fig. 9 course (30 s, 24 rays).

    PYTHONPATH=build/python:tests/python /usr/bin/python3 tests/bench/bench_python.py [build/carry]
"""
import json
import os
import subprocess
import sys
import tempfile
import time

import carry
import laws

exe = sys.argv[1] if len(sys.argv) > 1 else "build/carry"
N6 = "assets/scenarios/paper_n6.yaml"
FIG9 = "assets/courses/fig9.yaml"
laws.register()


def best(f, n=3):
    return min(f() for _ in range(n))


def cli_run():
    with tempfile.TemporaryDirectory() as d:
        out = subprocess.run([exe, "run", N6, "--out", d], capture_output=True, text=True, check=True).stdout
        return json.loads(out)["wall_seconds"]


def py_step(state_every=0, read="arrays"):
    """read: "arrays" (sim.state and five arrays), "state" (sim.state alone), "none"."""
    sim = carry.Simulation(carry.load(N6))
    t0 = time.perf_counter()
    if state_every:
        for _ in range(150000 // state_every):
            sim.step(state_every)
            if read != "none":
                st = sim.state
            if read == "arrays":
                st.com, st.com_velocity, st.positions, st.forces, st.estimates  # what an observer plots
    else:
        sim.step(150000)
    return time.perf_counter() - t0


def run_time(path, overrides):
    sim = carry.Simulation(carry.load(path, set=overrides))
    t0 = time.perf_counter()
    sim.run()
    return time.perf_counter() - t0, sim.summary()


# Interleaved, best of five each: this machine's noise moves single runs by 15 %.
cli, step, state, pieces, bare = (float("inf"),) * 5
for _ in range(5):
    cli, step, state = min(cli, cli_run()), min(step, py_step()), min(state, py_step(50))
    pieces, bare = min(pieces, py_step(50, "none")), min(bare, py_step(50, "state"))
print(f"machine: {os.uname().machine}, {os.cpu_count()} cores; carry {carry.__version__}")
print(f"paper_n6, 150000 steps: carry run {cli:.3f} s, sim.step from Python {step:.3f} s "
      f"({100 * (step / cli - 1):+.1f} %)")
print(f"sim.state and five of its arrays every 50 steps: {state:.3f} s ({100 * (state / step - 1):+.1f} % over sim.step alone; "
      f"{1e6 * (state - step) / 3000:.1f} us per read)")
print(f"  of which step(50) called 3000 times instead of step(150000) once {1e6 * (pieces - step) / 3000:.1f} us a call, "
      f"sim.state {1e6 * (bare - pieces) / 3000:.1f} us, the five arrays {1e6 * (state - bare) / 3000:.1f} us")

rows = []
for name, path, cpp, py, over in (
        ("PI law (eq. 3), paper_n6", N6, "pi", "python_pi", {"simulation.duration": 30}),
        ("FIRAS term, Fig. 9, 24 rays", FIG9, "firas", "python_firas", {"simulation.duration": 30})):
    key = "controller" if cpp == "pi" else "avoidance.law"
    t_cpp, s = min((run_time(path, {**over, key: {"kind": cpp} if cpp == "pi" else cpp}) for _ in range(3)),
                   key=lambda r: r[0])
    t_py, _ = min((run_time(path, {**over, key: {"kind": py} if cpp == "pi" else py}) for _ in range(3)),
                  key=lambda r: r[0])
    ticks = s["steps"] * s["robots"]  # control_dt 0: every robot acts at every step
    rows.append((name, t_cpp, t_py, 1e6 * t_cpp / ticks, 1e6 * (t_py - t_cpp) / ticks))
print("| law | C++ run [s] | Python run [s] | whole step per robot-tick, C++ [us] | "
      "added by the Python law per robot-tick [us] |")
print("| --- | ---: | ---: | ---: | ---: |")
for name, a, b, c, d in rows:
    print(f"| {name} | {a:.3f} | {b:.3f} | {c:.2f} | {d:.1f} |")
