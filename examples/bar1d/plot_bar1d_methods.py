#!/usr/bin/python3
"""The 1-D bar at 40 particles with the paper's three formulations and the package defaults
(files bar1d_{tl,ul,sul,tlhg,uld}.dat of run.sh): free-end displacement and velocity against
the analytic solution (one PNG) and a table of rms errors and energy drift.
Usage: plot_bar1d_methods.py <out folder>"""
import os
import sys

import matplotlib

sys.path.insert(0, os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", "..", "bench"))
import csph_metrics as metrics  # noqa: E402

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402
import numpy as np  # noqa: E402

V0, L, C = 5.0, 1.0, 500.0
UMAX, PERIOD = V0 * L / (4.0 * C), 4.0 * L / C
LABELS = {"tl": "total Lagrangian, no hourglass control",
          "ul": "paper's standard updated Lagrangian (update every 3 steps)",
          "sul": "paper's stabilised updated Lagrangian (every 3 steps, eta = 0.3)",
          "tlhg": "total Lagrangian, hourglass 0.25 (default)",
          "uld": "direct updated Lagrangian, every row rebuilt every 3 steps"}
folder = sys.argv[1]
runs = {name: np.loadtxt(os.path.join(folder, f"bar1d_{name}.dat")) for name in LABELS}

rows = ["| formulation | rms(u_B - exact)/u_max | rms(v_B - exact)/v0 | energy drift max abs(E-E0)/E0 |",
        "|---|---:|---:|---:|"]
for name, data in runs.items():
    rms_u = metrics.rms_relative(data[:, 2], data[:, 3], UMAX)
    rms_v = metrics.rms_relative(data[:, 4], data[:, 5], V0)
    drift = metrics.drift(data[:, 6])
    rows.append(f"| {LABELS[name]} | {rms_u:.4f} | {rms_v:.3f} | {drift:.2e} |")
table = "\n".join(rows)
print(table)
with open(os.path.join(folder, "bar1d_methods.md"), "w") as out:
    out.write("# 1-D bar, 40 particles, parameter set A, 2 periods\n\n" + table + "\n")

fig, (top, bottom) = plt.subplots(2, 1, figsize=(8, 7), sharex=True)
exact = runs["tl"]
top.plot(exact[:, 1] / PERIOD, exact[:, 3] / UMAX, "k-", lw=2, label="analytic")
bottom.plot(exact[:, 1] / PERIOD, exact[:, 5] / V0, "k-", lw=2, label="analytic")
for name, data in runs.items():
    top.plot(data[:, 1] / PERIOD, data[:, 2] / UMAX, lw=1, label=LABELS[name])
    bottom.plot(data[:, 1] / PERIOD, data[:, 4] / V0, lw=1, label=LABELS[name])
top.set_ylabel("u_B / u_max")
bottom.set_ylabel("v_B / v0")
bottom.set_xlabel("t / (4L/c)")
top.legend(fontsize=7, loc="lower left")
top.set_title("1-D bar, 40 particles: the paper's formulations and the package defaults")
fig.tight_layout()
fig.savefig(os.path.join(folder, "bar1d_methods.png"), dpi=120)
print(f"wrote {os.path.join(folder, 'bar1d_methods.md')} and bar1d_methods.png")
