#!/usr/bin/python3
"""The steady-state rotation against the robots' placement (issue 28, docs/analysis.md):
runs (or resumes) the two shipped sweeps of 100 random placements for each N = 2..16, one
with every robot's estimates at an equal share of the resistance (the assumption of the
paper's eq. 29), one with the paper's adaptive law from zero; compares the simulated
rotation and |sigma| with eq. (29)-(31) and with the steady state of eqs. (1)-(3) derived in
docs/analysis.md; draws the figures of docs/analysis.md and prints its tables.

    PYTHONPATH=build/python /usr/bin/python3 examples/python/steady_rotation.py [FIGURE_DIR] [SWEEP_DIR]
"""
import math
import sys

import matplotlib
matplotlib.use("Agg")
import matplotlib.pyplot as plt
import numpy as np

import carry

figures = sys.argv[1] if len(sys.argv) > 1 else "docs/analysis"
sweeps = sys.argv[2] if len(sys.argv) > 2 else "out"
runs = {kind: carry.sweep(f"assets/sweeps/steady_rotation_{kind}.yaml", jobs=0, out=f"{sweeps}/steady_rotation_{kind}")
        .results for kind in ("exact", "adaptive")}


def wrap_deg(a):
    return (np.asarray(a) + 180.0) % 360.0 - 180.0


def holds(pred, sim):
    """Within 10 % of the simulated value, or within 0.5 deg of it for small rotations."""
    d = np.abs(wrap_deg(pred - sim))
    return d <= np.maximum(0.1 * np.abs(sim), 0.5)


colours = plt.cm.viridis(np.linspace(0, 1, 7))
ns = sorted(runs["exact"]["robots.count"].unique())
print("| N | placements | eq. (29) holds within 10 % | steady state of eqs. (1)-(3) holds | median error of eq. (29) [deg] "
      "| median error of the steady state [deg] | median simulated rotation, absolute [deg] "
      "| adaptive law at 600 s: median rotation, absolute [deg] |")
print("| ---: | ---: | ---: | ---: | ---: | ---: | ---: | ---: |")
for n in ns:
    e = runs["exact"][runs["exact"]["robots.count"] == n]
    a = runs["adaptive"][runs["adaptive"]["robots.count"] == n]
    sim = e["total_rotation_deg"]
    p29, pss = e["prediction.theta_ss_deg"], e["prediction.steady_theta_ss_deg"]
    print(f"| {n} | {len(e)} | {100 * holds(p29, sim).mean():.0f} % | {100 * holds(pss, sim).mean():.0f} % "
          f"| {np.median(np.abs(wrap_deg(p29 - sim))):.2f} | {np.median(np.abs(wrap_deg(pss - sim))):.3f} "
          f"| {np.median(np.abs(sim)):.2f} | {np.median(np.abs(a['total_rotation_deg'])):.2f} |")

# The adaptive law at 600 s against the balance its own estimates imply (own_steady_theta_deg).
print()
print("| N | adaptive law: median rotation at 600 s, absolute [deg] | median error of eq. (29) [deg] "
      "| median error of the equal-share steady state [deg] | median error of the balance of its own estimates [deg] |")
print("| ---: | ---: | ---: | ---: | ---: |")
for n in ns:
    a = runs["adaptive"][runs["adaptive"]["robots.count"] == n]
    sim = a["total_rotation_deg"]
    err = lambda col: np.median(np.abs(wrap_deg(a[col] - sim)))
    print(f"| {n} | {np.median(np.abs(sim)):.2f} | {err('prediction.theta_ss_deg'):.2f} "
          f"| {err('prediction.steady_theta_ss_deg'):.2f} | {err('prediction.own_steady_theta_deg'):.4f} |")

# The paper's implicit assumption: Coulomb shares balanced about the centre of mass
# (sum_i eps_i r_i = 0, sum_i eps_i = 1, the least-norm eps), viscous shares equal. Each
# robot's own theta0 through robots.overrides; the steady state from the same balance:
# K sin theta + b sin(theta + beta) = 0, K = k_I (rho^2 - |S|^2 / N), b = mu_v v_des |S| / N.
print()
print("| N | placements, balanced Coulomb shares | median error of eq. (29) [deg] | median error of the steady state [deg] "
      "| largest error of the steady state [deg] |")
print("| ---: | ---: | ---: | ---: | ---: |")
for n in (4, 8):
    d29, dss = [], []
    for seed in range(1, 11):
        base = carry.load("assets/scenarios/paper_n6.yaml", set={
            "robots": {"count": n, "placement": "random", "mass": 0.05, "radius": 0.03}, "simulation.seed": seed,
            "simulation.duration": 600, "outputs.telemetry_interval": 10})
        d = base.to_dict()
        attach = np.array(d["robots"]["attach"], float)
        m = d["payload"]["mass"] + n * d["robots"]["mass"]
        r = attach - d["robots"]["mass"] * attach.sum(axis=0) / m  # from the system's centre (payload at rest, angle 0)
        eps = np.linalg.lstsq(np.vstack([np.ones(n), r.T]), np.array([1.0, 0.0, 0.0]), rcond=None)[0]
        fc = d["floor"]["mu_f"] * m * d["floor"]["g"]
        h = d["task"]["heading"]
        over = [{"robot": i + 1, "controller": {"theta0": [m / n, float(eps[i] * fc * math.cos(h)),
                                                            float(eps[i] * fc * math.sin(h)), d["floor"]["mu_v"] / n]}}
                for i in range(n)]
        sim = carry.Simulation(base.with_set({"controller": {"kind": "pi", "k": 0.2, "k_i": 0.01}, "robots.overrides": over}))
        sim.run()
        s = sim.summary()
        p = s["prediction"]
        rho2, S, beta = p["rho"] ** 2, p["arm_sum"], math.radians(p["beta_deg"])
        K, b = 0.01 * (rho2 - S * S / n), p["b"]
        steady = math.degrees(math.atan2(-b * math.sin(beta), K + b * math.cos(beta)))
        d29.append(abs(wrap_deg(p["theta_ss_deg"] - s["total_rotation_deg"])))
        dss.append(abs(wrap_deg(steady - s["total_rotation_deg"])))
    print(f"| {n} | 10 | {np.median(d29):.2f} | {np.median(dss):.3f} | {max(dss):.3f} |")

# 1. predicted against simulated rotation, both predictions, estimates exact.
fig, axes = plt.subplots(1, 2, figsize=(10, 4.6), sharey=True)
for ax, col, title in ((axes[0], "prediction.theta_ss_deg", "eq. (29)"),
                       (axes[1], "prediction.steady_theta_ss_deg", "steady state of eqs. (1)-(3)")):
    for c, n in zip(colours, ns):
        e = runs["exact"][runs["exact"]["robots.count"] == n]
        ax.scatter(e[col], e["total_rotation_deg"], s=9, color=c, label=f"N = {n}")
    ax.plot([-180, 180], [-180, 180], color="grey", lw=0.8)
    ax.set_xlim(-185, 185)
    ax.set_xlabel(f"predicted theta_ss [deg], {title}")
    ax.set_title(title)
axes[0].set_ylabel("simulated theta at 600 s [deg]")
axes[1].legend(fontsize=7, loc="lower right")
fig.suptitle("700 random placements, estimates at equal shares of the resistance (PI law, theta0 exact)")
fig.tight_layout()
fig.savefig(f"{figures}/theta_predicted_vs_simulated.png", dpi=110)

# 2. |sigma|, both predictions.
fig, axes = plt.subplots(1, 2, figsize=(10, 4.6), sharey=True)
for ax, col, title in ((axes[0], "prediction.error_norm", "eq. (31)"),
                       (axes[1], "prediction.steady_error_norm", "steady state: |S|/N sqrt(2 (1 - cos theta))")):
    for c, n in zip(colours, ns):
        e = runs["exact"][runs["exact"]["robots.count"] == n]
        ax.scatter(np.maximum(e[col], 1e-5), np.maximum(e["prediction.simulated_error_norm"], 1e-5), s=9, color=c,
                   label=f"N = {n}")
    ax.plot([1e-5, 10], [1e-5, 10], color="grey", lw=0.8)
    ax.set_xscale("log")
    ax.set_yscale("log")
    ax.set_xlabel(f"predicted |sigma| [m], {title}")
axes[0].set_ylabel("simulated |sigma| at 600 s [m] (floored at 1e-5)")
axes[1].legend(fontsize=7)
fig.tight_layout()
fig.savefig(f"{figures}/sigma_predicted_vs_simulated.png", dpi=110)

# 3. error against N, and the adaptive law's rotation against both predictions.
fig, axes = plt.subplots(1, 2, figsize=(10, 4))
for kind, marker in (("exact", "o"), ("adaptive", "s")):
    r = runs[kind]
    for col, label, style in (("prediction.theta_ss_deg", "eq. (29)", "-"),
                              ("prediction.steady_theta_ss_deg", "steady state", "--")):
        med = [np.median(np.abs(wrap_deg(r[r["robots.count"] == n][col] - r[r["robots.count"] == n]["total_rotation_deg"])))
               for n in ns]
        axes[0].plot(ns, med, style, marker=marker, label=f"{label}, {kind} estimates")
axes[0].set_xscale("log", base=2)
axes[0].set_yscale("log")
axes[0].set_xlabel("robots N")
axes[0].set_ylabel("median |predicted - simulated| [deg]")
axes[0].legend(fontsize=7)
r = runs["exact"]
b_med = [r[r["robots.count"] == n]["prediction.b"].median() for n in ns]
s_med = [r[r["robots.count"] == n]["prediction.arm_sum"].median() for n in ns]
axes[1].plot(ns, b_med, "o-", label="b (eq. 14), median")
axes[1].plot(ns, [b_med[0] * ns[0] / n for n in ns], ":", color="grey", label="b(2) 2/N")
axes[1].plot(ns, [0.03 * s for s in s_med], "s--", label="mu_v v_des |sum r_i|, median (b N)")
axes[1].set_xscale("log", base=2)
axes[1].set_yscale("log")
axes[1].set_xlabel("robots N")
axes[1].set_ylabel("[N m]")
axes[1].legend(fontsize=7)
fig.tight_layout()
fig.savefig(f"{figures}/error_and_b_vs_n.png", dpi=110)

# 4. the placement with the least simulated rotation for each of three team sizes.
fig, axes = plt.subplots(1, 3, figsize=(12, 3.4))
for ax, n in zip(axes, (3, 6, 12)):
    e = r[r["robots.count"] == n]
    best = e.loc[e["total_rotation_deg"].abs().idxmin()]
    worst = e.loc[e["total_rotation_deg"].abs().idxmax()]
    for row, colour, label in ((best, "tab:green", "least"), (worst, "tab:red", "most")):
        sc = carry.load("assets/scenarios/paper_n6.yaml", set={
            "robots": {"count": n, "placement": "random", "mass": 0.05, "radius": 0.03},
            "simulation.seed": int(row["simulation.seed"])}).to_dict()
        pts = np.array(sc["robots"]["attach"])
        ax.scatter(pts[:, 0], pts[:, 1], color=colour, s=18,
                   label=f"{label}: seed {int(row['simulation.seed'])}, {row['total_rotation_deg']:.2f} deg")
        com = 0.05 * pts.sum(axis=0) / (1.0 + 0.05 * n)
        S = (pts - com).sum(axis=0)
        ax.annotate("", xy=com + 0.5 * S / max(np.linalg.norm(S), 1e-9), xytext=com,
                    arrowprops=dict(arrowstyle="->", color=colour))
    w, h = 1.0, 0.4472
    ax.plot([-w, w, w, -w, -w], [-h, -h, h, h, -h], color="black", lw=1)
    hd = math.radians(30)
    ax.annotate("", xy=(0.6 * math.cos(hd), 0.6 * math.sin(hd)), xytext=(0, 0),
                arrowprops=dict(arrowstyle="->", color="grey", ls="--"))
    ax.set_aspect("equal")
    ax.set_xlim(-1.3, 1.3)
    ax.set_ylim(-0.8, 0.9)
    ax.set_title(f"N = {n}")
    ax.legend(fontsize=7, loc="lower left")
fig.suptitle("least and most turning placements (arrows: direction of sum r_i; dashed: the heading)")
fig.tight_layout()
fig.savefig(f"{figures}/best_placements.png", dpi=110)
print(f"wrote {figures}/theta_predicted_vs_simulated.png, sigma_predicted_vs_simulated.png, "
      f"error_and_b_vs_n.png, best_placements.png")
