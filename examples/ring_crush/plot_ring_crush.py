#!/usr/bin/python3
"""Snapshots of the crushed ring (in.ring_crush), one row per run, the particles coloured by the
half of the ring they started in, and the gap between the inner surfaces across the central
band (|x| < 15 mm): for every 1 mm column, the lowest particle of the upper half's inner layer
minus the highest of the lower half's; negative means the surfaces passed through each other.
Usage: plot_ring_crush.py LABEL=PREFIX [LABEL=PREFIX ...]. Writes ring_crush.png."""
import sys

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402
import numpy as np  # noqa: E402

SNAPSHOTS = ["4", "8", "12", "16", "26"]
INNER = 0.035
SPACING = 0.001


def read_dump(name):
    lines = open(name).read().splitlines()
    start = lines.index(next(line for line in lines if line.startswith("ITEM: ATOMS")))
    return np.array([[float(v) for v in line.split()] for line in lines[start + 1:]])


def inner_gap(atoms):
    """the smallest gap between the inner layers over the central columns (m)"""
    x, y, x0, y0 = atoms[:, 2], atoms[:, 3], atoms[:, 7], atoms[:, 8]
    inner = np.hypot(x0, y0) < INNER + SPACING
    gaps = []
    for left in np.arange(-0.015, 0.015, SPACING):
        column = (x >= left) & (x < left + SPACING) & inner
        upper, lower = y[column & (y0 > 0)], y[column & (y0 < 0)]
        if len(upper) and len(lower):
            gaps.append(upper.min() - lower.max())
    return min(gaps) if gaps else float("nan")


def main():
    runs = [argument.split("=") for argument in sys.argv[1:]]
    figure, axes = plt.subplots(len(runs), len(SNAPSHOTS), figsize=(14, 3.0 * len(runs)),
                                squeeze=False)
    for row, (label, prefix) in zip(axes, runs):
        for axis, time in zip(row, SNAPSHOTS):
            atoms = read_dump(f"{prefix}.{time}.dump")
            gap = inner_gap(atoms)
            colour = np.where(atoms[:, 8] > 0, "C0", "C3")
            axis.scatter(atoms[:, 2], atoms[:, 3], c=colour, s=0.8)
            axis.set_aspect("equal")
            axis.set_xlim(-0.07, 0.07)
            axis.set_ylim(-0.045, 0.045)
            axis.set_xticks([])
            axis.set_yticks([])
            axis.set_title(f"{label}, {time} ms, inner gap {gap * 1e3:.2f} mm", fontsize=8)
        final = inner_gap(read_dump(f"{prefix}.{SNAPSHOTS[-1]}.dump"))
        print(f"{label}: smallest gap between the inner surfaces at {SNAPSHOTS[-1]} ms "
              f"{final * 1e3:.3f} mm (negative: passed through)")
    figure.tight_layout()
    figure.savefig("ring_crush.png", dpi=110)


if __name__ == "__main__":
    main()
