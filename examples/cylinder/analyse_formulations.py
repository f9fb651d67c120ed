#!/usr/bin/python3
"""Table and figure of run_formulations.sh: for each formulation the rms difference of the tip
displacement from total Lagrangian CSPH, the energy drift, the zero-energy-mode indicator
(largest and mean non-affine partner offset, see compute csph/atom nonaffine), the number of
reference updates and the cost (pair time per particle-step).
Usage: analyse_formulations.py <out folder>"""
import os
import re
import sys

import matplotlib

sys.path.insert(0, os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", "..", "bench"))
import csph_metrics as metrics  # noqa: E402

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402
import numpy as np  # noqa: E402

CASES = {"tl0": "total Lagrangian, hourglass 0 (reference)",
         "tl": "total Lagrangian, hourglass 0.25 (default)",
         "ul3": "direct UL, update every 3 (default distortion)",
         "ul3_d0": "direct UL, every stencil rebuilt every 3 steps",
         "ul20_d0.05": "direct UL, update every 20, distortion 0.05",
         "pul3": "paper's standard UL, every 3", "pul20": "paper's standard UL, every 20",
         "psul3": "paper's stabilised UL eta 1 (h lab), every 3",
         "psul20": "paper's stabilised UL eta 1 (h lab), every 20",
         "psul3_local": "paper's stabilised UL eta 1 (h local), every 3"}
folder = sys.argv[1]


def load(name):
    # step, time, ux, uy, uz, |u|, kinetic, potential, total, indicator max, indicator mean
    return np.loadtxt(os.path.join(folder, f"form_{name}.tip.dat"))


def cost(name):
    log = open(os.path.join(folder, f"log.form_{name}")).read()
    loops = re.findall(r"for (\d+) steps with (\d+) atoms", log)
    if len(loops) < 2 or "ERROR" in log:    # the run stopped with an error
        return float("nan"), -1
    steps, atoms = map(int, loops[-1])
    pair = float(re.findall(r"^Pair\s+\|\s+([0-9.eE+-]+)", log, re.M)[-1])
    updates = re.findall(r"(\d+) reference updates in this run", log)
    return 1e6 * pair / (steps * atoms), int(updates[-1]) if updates else 0


runs = {name: load(name) for name in CASES}
tl = runs["tl0"]
scale = np.max(np.abs(tl[:, 2]))
tl_cost = cost("tl0")[0]
rows = ["| formulation | rms(u_tip - u_tip TL) / max abs u_tip TL | max abs u_y (m) | energy drift max abs(E-E0)/E0 | "
        "indicator max / mean at end | updates | pair us per particle-step | cost / TL |",
        "|---|---:|---:|---:|---:|---:|---:|---:|"]
for name, data in runs.items():
    error = metrics.tip_error(data[:, 1], data[:, 2:5], tl[:, 1], tl[:, 2:5])
    drift = metrics.drift(data[:, 8])
    per_step, updates = cost(name)
    failed = " (stopped at t = {:.2f} s: see its log)".format(data[-1, 1]) if updates < 0 else ""
    rows.append(f"| {CASES[name]}{failed} | {error:.3f} | {np.max(np.abs(data[:, 3])):.1e} | {drift:.2e} | "
                f"{data[-1, 9]:.3f} / {data[-1, 10]:.3f} | {updates} | {per_step:.3f} | "
                f"{per_step / tl_cost:.2f} |")
table = "\n".join(rows)
print(table)
with open(os.path.join(folder, "formulations.md"), "w") as out:
    out.write("# Bending cylinder, 1845 particles, 4.5 s: TL and the updated Lagrangian forms\n\n"
              + table + "\n")

fig, axes = plt.subplots(3, 1, figsize=(8, 9), sharex=True)
for name, data in runs.items():
    style = "k-" if name == "tl0" else "-"
    axes[0].plot(data[:, 1], data[:, 2], style, lw=1.5 if name == "tl0" else 1, label=CASES[name])
    axes[1].plot(data[:, 1], data[:, 8] / data[0, 8] - 1.0, style, lw=1, label=CASES[name])
    axes[2].semilogy(data[:, 1], data[:, 10], style, lw=1, label=CASES[name])
axes[0].set_ylabel("tip u_x (m)")
axes[1].set_ylabel("(E - E0) / E0")
axes[2].set_ylabel("mean hourglass indicator")
axes[2].set_xlabel("t (s)")
axes[0].legend(fontsize=7)
axes[0].set_title("Bending cylinder, 1845 particles")
fig.tight_layout()
fig.savefig(os.path.join(folder, "formulations.png"), dpi=120)
print(f"wrote {os.path.join(folder, 'formulations.md')} and formulations.png")
