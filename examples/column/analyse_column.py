#!/usr/bin/python3
"""Table and figure of run.sh: for each run of the twisting column the largest mean and maximum
zero-energy-mode indicator over time (compute csph/atom nonaffine), the energy drift and the
twist of the top; the figure shows the mean indicator over time and the final deformed columns
coloured by the indicator.
Usage: analyse_column.py <out folder>"""
import glob
import os
import sys

sys.path.insert(0, os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", "..", "bench"))
import csph_metrics as metrics    # noqa: E402

# columns of <name>.tip.dat (examples/cylinder/in.cylinder)
T, UZ, ETOTAL, MODE_MAX, MODE_AVE = 1, 4, 8, 9, 10


def last_frame(path):
    """x y z nonaffine of the last frame of a dump written by in.cylinder (dump_every)"""
    frames = open(path).read().split("ITEM: TIMESTEP")
    lines = frames[-1].split("ITEM: ATOMS")[1].strip().splitlines()
    header = lines[0].split()
    rows = [list(map(float, line.split())) for line in lines[1:]]
    pick = [header.index(name) for name in ("x", "y", "z", "nonaffine")]
    return [[row[c] for c in pick] for row in rows]


def main():
    folder = sys.argv[1]
    names = sorted(os.path.basename(p)[:-8] for p in glob.glob(os.path.join(folder, "column_*.tip.dat")))
    lines = ["| run | end t (s) | mean indicator (max over t) | max indicator (max over t) | "
             "energy drift |", "|---|---:|---:|---:|---:|"]
    import matplotlib
    matplotlib.use("Agg")
    import matplotlib.pyplot as plt
    fig = plt.figure(figsize=(12, 5))
    history = fig.add_subplot(1, 2, 1)
    for name in names:
        rows = metrics.read_series(os.path.join(folder, name + ".tip.dat"))
        lines.append(f"| {name[7:]} | {rows[-1, T]:.3f} | {rows[:, MODE_AVE].max():.4f} | "
                     f"{rows[:, MODE_MAX].max():.3f} | {metrics.drift(rows[:, ETOTAL]):.2e} |")
        history.semilogy(rows[:, T], rows[:, MODE_AVE], label=name[7:])
    history.axhline(0.05, color="k", ls=":", lw=0.8)
    history.set_xlabel("t (s)")
    history.set_ylabel("mean zero-energy-mode indicator")
    history.legend(fontsize=7)
    dumps = sorted(glob.glob(os.path.join(folder, "column_*_h0.1.dump")))
    for i, path in enumerate(dumps[:3]):
        ax = fig.add_subplot(1, 2 * len(dumps[:3]), len(dumps[:3]) + i + 1, projection="3d")
        atoms = last_frame(path)
        x, y, z, mode = (list(c) for c in zip(*atoms))
        points = ax.scatter(x, y, z, c=mode, s=2, cmap="viridis", vmin=0.0, vmax=0.1)
        ax.set_title(os.path.basename(path)[7:-5], fontsize=8)
        ax.set_box_aspect((1, 1, 4))
        ax.set_axis_off()
    if dumps:
        fig.colorbar(points, ax=fig.axes[1:], shrink=0.6, label="nonaffine indicator")
    fig.savefig(os.path.join(folder, "column.png"), dpi=110)
    open(os.path.join(folder, "column.md"), "w").write("\n".join(lines) + "\n")
    print("\n".join(lines))


if __name__ == "__main__":
    main()
