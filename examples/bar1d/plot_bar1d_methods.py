#!/usr/bin/python3
"""The 1-D bar at 40 particles with the three formulations (files bar1d_{tl,ul,sul}.dat of
run.sh): free-end displacement and velocity against the analytic solution (one PNG) and a table
of rms errors and energy drift.  Usage: plot_bar1d_methods.py <out folder>"""
import os
import sys

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402
import numpy as np  # noqa: E402

V0, L, C = 5.0, 1.0, 500.0
UMAX, PERIOD = V0 * L / (4.0 * C), 4.0 * L / C
LABELS = {"tl": "total Lagrangian", "ul": "standard updated Lagrangian (update every 3 steps)",
          "sul": "stabilised updated Lagrangian (every 3 steps, eta = 0.3)"}
folder = sys.argv[1]
runs = {name: np.loadtxt(os.path.join(folder, f"bar1d_{name}.dat")) for name in LABELS}

rows = ["| formulation | rms(u_B - exact)/u_max | rms(v_B - exact)/v0 | energy drift max abs(E-E0)/E0 |",
        "|---|---:|---:|---:|"]
for name, data in runs.items():
    rms_u = np.sqrt(np.mean(((data[:, 2] - data[:, 3]) / UMAX) ** 2))
    rms_v = np.sqrt(np.mean(((data[:, 4] - data[:, 5]) / V0) ** 2))
    drift = np.max(np.abs(data[:, 6] - data[0, 6])) / data[0, 6]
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
top.set_title("1-D bar, 40 particles: TL, standard UL and stabilised UL")
fig.tight_layout()
fig.savefig(os.path.join(folder, "bar1d_methods.png"), dpi=120)
print(f"wrote {os.path.join(folder, 'bar1d_methods.md')} and bar1d_methods.png")
