#!/usr/bin/python3
"""Table and figure of the bending-cylinder runs of run.sh: measured bending period, largest
tip deflection and its time, out-of-plane tip motion, energy drift, wall time per particle-step,
and the frame-invariance difference of the rotated body.  Usage: analyse_cylinder.py <out folder>"""
import os
import re
import sys

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402
import numpy as np  # noqa: E402

folder = sys.argv[1]


def history(name):
    # columns: step, time, ux, uy, uz, |u|, kinetic, potential, total energy
    return np.loadtxt(os.path.join(folder, f"{name}.tip.dat"), comments="#")


def timing(name):
    text = open(os.path.join(folder, f"log.{name}")).read()
    match = re.findall(r"Loop time of ([0-9.eE+-]+) on (\d+) procs for (\d+) steps with (\d+) atoms",
                       text)[-1]
    seconds, ranks, steps, atoms = float(match[0]), int(match[1]), int(match[2]), int(match[3])
    return ranks, atoms, steps, 1e6 * seconds / (steps * atoms)


def crossings(t, u, upward):
    """times where u changes sign in the given sense (linear interpolation)"""
    found = []
    for i in range(1, len(u)):
        if (u[i - 1] < 0.0 < u[i]) if upward else (u[i - 1] > 0.0 > u[i]):
            found.append(t[i - 1] - u[i - 1] * (t[i] - t[i - 1]) / (u[i] - u[i - 1]))
    return found


rows = ["| particles | ranks | period (s) | first max u_x (m) | at t (s) | max abs u_y (m) | "
        "energy drift max abs(E-E0)/E0 | final (E-E0)/E0 | wall us per particle-step |",
        "|---:|---:|---:|---:|---:|---:|---:|---:|---:|"]
runs = {}
for name in ("cylinder_h0.081", "cylinder_h0.081_np2", "cylinder_h0.0405", "cylinder_h0.0405_np2"):
    data = history(name)
    runs[name] = data
    t, ux, uy, energy = data[:, 1], data[:, 2], data[:, 3], data[:, 8]
    down, up = crossings(t, ux, False), crossings(t, ux, True)
    # the tip starts at zero moving in +x: it crosses downward near T/2 and upward near T
    period = up[0] if up else (2.0 * down[0] if down else float("nan"))
    # the first swing: up to the first return through the vertical
    first_swing = t < down[0] if down else np.ones_like(t, dtype=bool)
    peak = int(np.argmax(np.where(first_swing, ux, -np.inf)))
    e0 = energy[0]
    ranks, atoms, steps, per_step = timing(name)
    rows.append(f"| {atoms} | {ranks} | {period:.3f} | {ux[peak]:.4f} | {t[peak]:.3f} | "
                f"{np.max(np.abs(uy)):.1e} | {np.max(np.abs(energy - e0)) / e0:.2e} | "
                f"{(energy[-1] - e0) / e0:+.2e} | {per_step:.3f} |")

straight, rotated = runs["cylinder_h0.081"], history("cylinder_rotated")
n = min(len(straight), len(rotated))
invariance = np.max(np.abs(straight[:n, 5] - rotated[:n, 5]))
table = "\n".join(rows)
table += (f"\n\nFrame invariance (1845 particles, body and velocity rotated 30 deg about z and 20 deg "
          f"about x): largest difference of the tip displacement magnitude {invariance:.2e} m "
          f"(largest magnitude {np.max(straight[:, 5]):.3f} m).\n")
print(table)
with open(os.path.join(folder, "cylinder.md"), "w") as out:
    out.write("# Bending cylinder, total Lagrangian CSPH\n\n" + table)

fig, (top, bottom) = plt.subplots(2, 1, figsize=(8, 7), sharex=True)
for name, label in (("cylinder_h0.081", "1845 particles (h = 0.081 m)"),
                    ("cylinder_h0.0405", "15633 particles (h = 0.0405 m)")):
    data = runs[name]
    top.plot(data[:, 1], data[:, 2], label=f"u_x, {label}")
    top.plot(data[:, 1], data[:, 4], "--", label=f"u_z, {label}")
    bottom.plot(data[:, 1], data[:, 8] / data[0, 8] - 1.0, label=label)
top.plot(rotated[:, 1], rotated[:, 5], ":", color="k", label="|u|, 1845 rotated 30/20 deg")
top.set_ylabel("tip displacement (m)")
top.legend(fontsize=8)
top.set_title("Bending cylinder: tip (top centre) displacement")
bottom.set_ylabel("(E - E0) / E0")
bottom.set_xlabel("t (s)")
bottom.legend(fontsize=8)
fig.tight_layout()
fig.savefig(os.path.join(folder, "cylinder.png"), dpi=120)
print(f"wrote {os.path.join(folder, 'cylinder.md')} and cylinder.png")
