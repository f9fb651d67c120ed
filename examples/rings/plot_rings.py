#!/usr/bin/python3
"""Plots of the colliding rings (in.rings): the energy histories of each run given and its
snapshots. Usage: plot_rings.py LABEL=PREFIX [LABEL=PREFIX ...] (PREFIX as the run's -var out).
Writes rings_energy.png and PREFIX_snapshots.png, and prints each run's energy balance,
largest overlap and rebound speed."""
import sys

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402
import numpy as np  # noqa: E402

SNAPSHOTS = ["1.38", "5.17", "7.38", "11.46", "15.4"]


def read_dump(name):
    lines = open(name).read().splitlines()
    start = lines.index(next(line for line in lines if line.startswith("ITEM: ATOMS")))
    return np.array([[float(v) for v in line.split()] for line in lines[start + 1:]])


def summary(label, history):
    total = history[:, 5]
    drift = np.max(np.abs(total - total[0])) / total[0]
    print(f"{label}: energy balance max |E(t) - E(0)| / E(0) = {drift:.2e}, largest overlap "
          f"(d - r)/d = {history[:, 7].max():.3f}, most touching pairs {history[:, 6].max():.0f}, "
          f"rebound speed {-history[-1, 8]:.4f} m/s (approach {history[0, 8]:.4f})")


def plot_energies(runs, out="rings_energy.png"):
    figure, axes = plt.subplots(figsize=(7, 4.2))
    styles = ["-", "--", ":", "-."]
    for (label, history), style in zip(runs, styles):
        t = history[:, 1] * 1.0e3
        for column, name, colour in ((2, "kinetic", "C0"), (3, "strain", "C1"),
                                     (4, "contact", "C2"), (5, "total", "k")):
            axes.plot(t, history[:, column], style, color=colour, label=f"{name} ({label})")
    axes.set_xlabel("time (ms)")
    axes.set_ylabel("energy per unit thickness (J/m)")
    axes.set_title("Colliding rubber rings, csph/contact")
    axes.legend(fontsize=7, ncol=2)
    figure.tight_layout()
    figure.savefig(out, dpi=120)


def plot_snapshots(label, prefix):
    figure, axes = plt.subplots(1, len(SNAPSHOTS), figsize=(15, 3.2))
    for axis, time in zip(axes, SNAPSHOTS):
        atoms = read_dump(f"{prefix}.{time}.dump")
        speed = np.hypot(atoms[:, 4], atoms[:, 5])
        axis.scatter(atoms[:, 2], atoms[:, 3], c=speed, s=0.6, cmap="viridis", vmin=0, vmax=8)
        axis.set_aspect("equal")
        axis.set_xlim(-0.13, 0.13)
        axis.set_ylim(-0.07, 0.07)
        axis.set_title(f"{label}, t = {time} ms", fontsize=9)
        axis.set_xticks([])
        axis.set_yticks([])
    figure.tight_layout()
    figure.savefig(f"{prefix}_snapshots.png", dpi=110)


def main():
    runs = []
    for argument in sys.argv[1:]:
        label, prefix = argument.split("=")
        history = np.loadtxt(f"{prefix}.energy.dat")
        summary(label, history)
        runs.append((label, history))
        plot_snapshots(label, prefix)
    plot_energies(runs)


if __name__ == "__main__":
    main()
