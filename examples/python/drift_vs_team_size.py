#!/usr/bin/python3
"""Runs the shipped sweep of drift against team size (random placements, N = 2 to 16)
on every core and plots the final drift and rotation against N from its results.

    PYTHONPATH=build/python /usr/bin/python3 examples/python/drift_vs_team_size.py [OUT.png] [SWEEP_OUT_DIR] [SWEEP]
"""
import sys

import matplotlib
matplotlib.use("Agg")
import matplotlib.pyplot as plt

import carry

out = sys.argv[1] if len(sys.argv) > 1 else "drift_vs_team_size.png"
folder = sys.argv[2] if len(sys.argv) > 2 else "out/drift_vs_team_size"
sweep = sys.argv[3] if len(sys.argv) > 3 else "assets/sweeps/drift_vs_team_size.yaml"

res = carry.sweep(sweep, jobs=0, out=folder)
df = res.results
df["abs_drift"] = df["final_drift"].abs()
df["abs_rotation_deg"] = df["total_rotation_deg"].abs()
by_n = df.groupby("robots.count")[["abs_drift", "abs_rotation_deg"]].agg(["median", "min", "max"])

fig, (a, b) = plt.subplots(1, 2, figsize=(9, 3.6))
for ax, col, label in ((a, "abs_drift", "|final drift| [m]"), (b, "abs_rotation_deg", "|rotation| [deg]")):
    ax.scatter(df["robots.count"], df[col], s=10, alpha=0.5, label="runs")
    ax.plot(by_n.index, by_n[(col, "median")], "o-", color="black", label="median")
    ax.set_xscale("log", base=2)
    ax.set_xlabel("robots N")
    ax.set_ylabel(label)
a.legend()
fig.suptitle(f"{len(df)} runs, {res.ran} run now, {res.skipped} resumed")
fig.tight_layout()
fig.savefig(out, dpi=120)
print(by_n.round(4).to_string())
print(f"wrote {out}")
