#!/usr/bin/python3
"""Table and figure of the 1-D bar runs: free-end displacement and velocity against the analytic
solution, rms error of u_B/u_max and energy drift per resolution, with the default hourglass
control (bar1d_N<n>.dat) and without it (bar1d_N<n>_hg0.dat).
Usage: plot_bar1d.py <folder with bar1d_N*.dat>"""
import glob
import os
import re
import sys

import matplotlib

sys.path.insert(0, os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", "..", "bench"))
import csph_metrics as metrics  # noqa: E402

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402
import numpy as np  # noqa: E402

V0, L, C = 5.0, 1.0, 500.0
UMAX = V0 * L / (4.0 * C)
PERIOD = 4.0 * L / C

folder = sys.argv[1]
runs, plain = {}, {}
for path in glob.glob(os.path.join(folder, "bar1d_N*.dat")):
    match = re.search(r"N(\d+)(_hg0)?\.dat$", os.path.basename(path))
    # columns: step, time, u_B, u_exact, v_B, v_exact, total energy
    (plain if match.group(2) else runs)[int(match.group(1))] = np.loadtxt(path, comments="#")
if not runs:
    sys.exit(f"no bar1d_N*.dat in {folder}")


def measures(data):
    return (metrics.rms_relative(data[:, 2], data[:, 3], UMAX),
            metrics.rms_relative(data[:, 4], data[:, 5], V0), metrics.drift(data[:, 6]))


rows = ["| particles | rms(u_B - exact)/u_max | rms(v_B - exact)/v0 | energy drift (max abs(E - E0)/E0) "
        "| without hourglass control: rms u, drift |", "|---:|---:|---:|---:|---:|"]
for n in sorted(runs):
    rms, vel, drift = measures(runs[n])
    other = f"{measures(plain[n])[0]:.4f}, {measures(plain[n])[2]:.2e}" if n in plain else ""
    rows.append(f"| {n} | {rms:.4f} | {vel:.3f} | {drift:.2e} | {other} |")
table = "\n".join(rows)
print(table)
with open(os.path.join(folder, "bar1d.md"), "w") as out:
    out.write("# 1-D bar, total Lagrangian CSPH (parameter set A, 2 periods)\n\n" + table + "\n")

fig, (top, bottom) = plt.subplots(2, 1, figsize=(8, 7), sharex=True)
finest = max(runs)
exact = runs[finest]
top.plot(exact[:, 1] / PERIOD, exact[:, 3] / UMAX, "k-", lw=2, label="analytic")
bottom.plot(exact[:, 1] / PERIOD, exact[:, 5] / V0, "k-", lw=2, label="analytic")
for n in sorted(runs):
    data = runs[n]
    top.plot(data[:, 1] / PERIOD, data[:, 2] / UMAX, lw=1, label=f"TL CSPH, {n} particles")
    bottom.plot(data[:, 1] / PERIOD, data[:, 4] / V0, lw=1, label=f"TL CSPH, {n} particles")
top.set_ylabel("u_B / u_max")
bottom.set_ylabel("v_B / v0")
bottom.set_xlabel("t / (4L/c)")
top.legend(fontsize=8, loc="lower left")
top.set_title("1-D bar: free-end displacement and velocity")
fig.tight_layout()
fig.savefig(os.path.join(folder, "bar1d.png"), dpi=120)
print(f"wrote {os.path.join(folder, 'bar1d.md')} and bar1d.png")
