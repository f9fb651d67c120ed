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


def last_frame(path):
    """x y z and the mode indicator of the last frame of a dump of in.cylinder (dump_every)"""
    frames = open(path).read().split("ITEM: TIMESTEP")
    lines = frames[-1].split("ITEM: ATOMS")[1].strip().splitlines()
    header = lines[0].split()
    rows = [list(map(float, line.split())) for line in lines[1:]]
    pick = [header.index(name) for name in ("x", "y", "z", "hourglass")]
    return [[row[c] for c in pick] for row in rows]


def main():
    folder = sys.argv[1]
    names = sorted(os.path.basename(p)[:-8]
                   for p in glob.glob(os.path.join(folder, "column_*.tip.dat")))
    lines = ["| run | end t (s) | mean indicator (max over t) | max indicator (max over t) | "
             "energy drift |", "|---|---:|---:|---:|---:|"]
    import matplotlib
    matplotlib.use("Agg")
    import matplotlib.pyplot as plt
    dumps = sorted(glob.glob(os.path.join(folder, "column_*_h0.1.dump")))[:3]
    fig = plt.figure(figsize=(13, 7))
    grid = fig.add_gridspec(1, 1 + len(dumps), width_ratios=[2.2] + [1] * len(dumps))
    history = fig.add_subplot(grid[0, 0])
    for name in names:
        series = metrics.read_series(os.path.join(folder, name + ".tip.dat"))
        lines.append(f"| {name[7:]} | {series['v_t'][-1]:.3f} | {series['c_mode_ave'].max():.4f} | "
                     f"{series['c_mode_max'].max():.3f} | {metrics.drift(series['v_etotal']):.2e} |")
        history.semilogy(series["v_t"], series["c_mode_ave"], label=name[7:])
    history.axhline(0.05, color="k", ls=":", lw=0.8)
    history.set_ylim(1.0e-4, 30.0)
    history.set_xlabel("t (s)")
    history.set_ylabel("mean zero-energy-mode indicator (hourglass)")
    history.legend(fontsize=7)
    points = None
    for i, path in enumerate(dumps):
        ax = fig.add_subplot(grid[0, i + 1], projection="3d")
        x, y, z, mode = (list(c) for c in zip(*last_frame(path)))
        points = ax.scatter(x, y, z, c=mode, s=4, cmap="viridis", vmin=0.0, vmax=0.1)
        ax.set_title(os.path.basename(path)[7:-5], fontsize=9)
        ax.set_box_aspect((1, 1, 4))
        ax.view_init(elev=15, azim=30)
        ax.set_axis_off()
    if points is not None:
        fig.subplots_adjust(left=0.06, right=0.9, wspace=0.0)
        fig.colorbar(points, cax=fig.add_axes([0.92, 0.25, 0.012, 0.5]),
                     label="hourglass indicator at 0.5 s")
    fig.savefig(os.path.join(folder, "column.png"), dpi=110)
    open(os.path.join(folder, "column.md"), "w").write("\n".join(lines) + "\n")
    print("\n".join(lines))


if __name__ == "__main__":
    main()
