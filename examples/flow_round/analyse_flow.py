#!/usr/bin/python3
"""Drag, energy balance and pictures of flow-round runs (<out>.dat and <out>.dump of
in.flow_round or bench/in.machdyn_flow_round).
Usage: analyse_flow.py OUT LABEL=NAME [LABEL=NAME ...]    (NAME: the -var out of a run; the
label may hold "=", the last one separates them)
Writes OUT.md (N over the last D of travel against 6 + pi, energy balance, travel reached) and
OUT.png (N against travel), and for each run with a dump NAME_snapshots.png (the particles
near the disc, coloured by plastic strain, at four travels)."""
import math
import os
import sys

import numpy as np

EXACT = 6.0 + math.pi    # Randolph & Houlsby (1984), smooth cylinder
K_SHEAR, DIAMETER = 1.0e4, 0.02    # k (Pa) and D (m) of in.flow_round


def history(name):
    """columns of <name>.dat: step, time, travel/D, N, kinetic, potential, wall, plastic work
    (CSPH) or internal energy (MACHDYN), mode indicator"""
    path = f"{name}.dat"
    return np.loadtxt(path, ndmin=2) if os.path.exists(path) else np.zeros((0, 9))


def summary(name, window=1.0):
    """N over the last `window` D of travel, the energy balance from the start of the disc's
    motion, the travel reached"""
    data = history(name)
    if len(data) < 3:
        return dict(travel=0.0, N=math.nan, spread=math.nan, balance=math.nan, error=math.nan)
    travel, drag = data[:, 2], data[:, 3]
    last = travel >= travel[-1] - window
    work = np.concatenate([[0.0], np.cumsum(0.5 * (drag[1:] + drag[:-1]) * np.diff(travel))])
    work *= K_SHEAR * DIAMETER * DIAMETER
    start = int(np.argmax(travel > 0.0))
    stored = data[:, 4] + data[:, 5] + data[:, 7]    # kinetic + potential (wall incl.) + plastic
    done = work[-1] - work[start]
    balance = ((stored[-1] - stored[start]) - done) / done if done > 0 else math.nan
    mean = float(drag[last].mean())
    return dict(travel=float(travel[-1]), N=mean, spread=float(drag[last].std()),
                balance=float(balance), error=(mean - EXACT) / EXACT)


def table(runs):
    lines = ["| run | travel reached (D) | N over the last D | std | vs 6 + pi | energy balance |",
             "|---|---:|---:|---:|---:|---:|"]
    for label, name in runs:
        s = summary(name)
        lines.append(f"| {label} | {s['travel']:.2f} | {s['N']:.3f} | {s['spread']:.2f} | "
                     f"{s['error']:+.1%} | {s['balance']:+.2e} |")
    return lines


def plot_history(runs, out):
    import matplotlib
    matplotlib.use("Agg")
    import matplotlib.pyplot as plt
    fig, ax = plt.subplots(figsize=(8, 4.5))
    for label, name in runs:
        data = history(name)
        if len(data):
            ax.plot(data[:, 2], data[:, 3], lw=0.8, label=label)
    ax.axhline(EXACT, color="k", ls="--", lw=1, label="6 + pi (Randolph & Houlsby)")
    ax.set_xlabel("disc travel / D")
    ax.set_ylabel("N = F / (k D)")
    ax.set_ylim(0, 14)
    ax.legend(fontsize=8)
    fig.tight_layout()
    fig.savefig(f"{out}.png", dpi=110)


def frames(path):
    """(step, rows id type x y eps_p vonmises) of a dump"""
    with open(path) as dump:
        while True:
            line = dump.readline()
            if not line:
                return
            if line.startswith("ITEM: TIMESTEP"):
                step = int(dump.readline())
                dump.readline()
                count = int(dump.readline())
                for _ in range(5):
                    dump.readline()
                rows = [dump.readline().split() for _ in range(count)]
                if len(rows[-1]) != len(rows[0]):    # the last frame of a run that stopped
                    return
                yield step, np.array(rows, float)


def plot_snapshots(name, travels=(0.5, 1.5, 2.5, 3.25), out=None):
    import matplotlib
    matplotlib.use("Agg")
    import matplotlib.pyplot as plt
    data = history(name)
    if not os.path.exists(f"{name}.dump") or not len(data):
        return
    steps, positions = data[:, 0], data[:, 2]
    if positions[-1] < travels[-1]:    # a run that stopped early: up to where it stopped
        travels = tuple(f * positions[-1] for f in (0.45, 0.8, 0.99))
    chosen, shown = [], list(travels)
    for step, atoms in frames(f"{name}.dump"):
        travel = float(np.interp(step, steps, positions))
        if shown and travel >= shown[0] - 0.05:
            chosen.append((travel, atoms))
            shown.pop(0)
    if not chosen:
        return
    fig, axes = plt.subplots(1, len(chosen), figsize=(4.2 * len(chosen), 4.4))
    for ax, (travel, atoms) in zip(np.atleast_1d(axes), chosen):
        centre = (-1.6 + travel) * DIAMETER
        x, y, strain = atoms[:, 2], atoms[:, 3], atoms[:, 4]
        near = (np.abs(x - centre) < 2.0 * DIAMETER) & (np.abs(y) < 2.0 * DIAMETER)
        dots = ax.scatter((x[near] - centre) / DIAMETER, y[near] / DIAMETER, c=strain[near],
                          s=2.0, cmap="viridis", vmin=0.0, vmax=2.0)
        ax.add_patch(plt.Circle((0, 0), 0.5, color="0.6"))
        ax.set_aspect("equal")
        ax.set_xlim(-2, 2)
        ax.set_ylim(-2, 2)
        ax.set_title(f"travel {travel:.2f} D", fontsize=9)
    fig.colorbar(dots, ax=axes, shrink=0.8, label="plastic strain")
    fig.savefig(out or f"{name}_snapshots.png", dpi=100)


def main():
    out, runs = sys.argv[1], [a.rsplit("=", 1) for a in sys.argv[2:]]
    with open(f"{out}.md", "w") as md:
        md.write("\n".join(table(runs)) + "\n")
    plot_history(runs, out)
    for _, name in runs:
        plot_snapshots(name)
    print("\n".join(table(runs)))


if __name__ == "__main__":
    main()
