#!/usr/bin/python3
"""The plate's resolution sweep driven from Python through LAMMPS's Python module: for each
spacing the script sets up in.plate2d (run 0), records the tip history with `fix vector`, runs,
reads the history back with extract_fix into numpy (no files), and reports the period against
thin-plate theory; writes out/plate_sweep_python.png and out/plate_sweep_python.md.
    tools/csph python examples/plate2d/sweep_python.py [--periods P] [--dx DX ...]
(tools/csph python puts the lammps module and liblammps.so of build/ on the paths.)"""
import argparse
import os
import sys
import tempfile

import numpy as np
from lammps import LMP_STYLE_GLOBAL, LMP_TYPE_ARRAY, lammps

HERE = os.path.dirname(os.path.abspath(__file__))
sys.path.insert(0, os.path.join(HERE, "..", "..", "bench"))
import csph_metrics as metrics    # noqa: E402

HISTORY_EVERY = 20    # steps between two rows of the tip history


def tip_history(dx, periods, pair):
    """Runs the plate at spacing dx for the given number of periods, particles at the centres
    of cells (the discrete plate has thickness H and free length L at every spacing); returns
    the time and the tip displacement u_y as numpy arrays, the theoretical period and the
    particle count."""
    scratch = tempfile.TemporaryDirectory()    # for the input's own history file
    lmp = lammps(cmdargs=["-log", "none", "-screen", "none", "-nocite",
                          "-var", "dx", repr(dx), "-var", "periods", "0", "-var", "pair", pair,
                          "-var", "layout", "cells",
                          "-var", "out", os.path.join(scratch.name, "plate"),
                          "-var", "geometry", os.path.join(HERE, "plate2d.geometry")])
    lmp.file(os.path.join(HERE, "in.plate2d"))    # set-up and run 0 (periods 0)
    period = lmp.extract_variable("period")
    steps = int(round(periods * period / lmp.extract_global("dt")))
    lmp.command(f"fix tip all vector {HISTORY_EVERY} v_t v_uy")
    lmp.command(f"run {steps}")
    rows = steps // HISTORY_EVERY + 1    # fix vector stores the run's first step too
    history = np.array([[lmp.numpy.extract_fix("tip", LMP_STYLE_GLOBAL, LMP_TYPE_ARRAY, row, col)
                         for col in (0, 1)] for row in range(rows)])
    particles = lmp.get_natoms()
    lmp.close()
    scratch.cleanup()
    return history[:, 0], history[:, 1], period, particles


def main():
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--dx", type=float, nargs="+", default=[0.004, 0.002, 0.001])
    parser.add_argument("--periods", type=float, default=2.0)
    parser.add_argument("--pair", default="csph/tlsph")
    args = parser.parse_args()
    out = os.path.join(HERE, "out")
    os.makedirs(out, exist_ok=True)
    lines = ["| dx (m) | particles | period (s) | vs thin-plate theory |", "|---:|---:|---:|---:|"]
    import matplotlib
    matplotlib.use("Agg")
    import matplotlib.pyplot as plt
    fig, ax = plt.subplots(figsize=(9, 4))
    for dx in args.dx:
        t, uy, theory, particles = tip_history(dx, args.periods, args.pair)
        measured = metrics.period(t, uy)
        lines.append(f"| {dx:g} | {particles} | {measured:.5f} | {measured / theory - 1:+.2%} |")
        print(lines[-1], flush=True)
        ax.plot(t, uy, label=f"dx = {dx:g} m ({particles} particles)")
    lines.append(f"\n{args.pair} over {args.periods:g} period(s); thin-plate theory "
                 f"{theory:.5f} s")
    open(os.path.join(out, "plate_sweep_python.md"), "w").write("\n".join(lines) + "\n")
    ax.set_xlabel("t (s)")
    ax.set_ylabel("tip u_y (m)")
    ax.set_title(f"Oscillating plate, {args.pair}, driven from Python")
    ax.legend()
    fig.tight_layout()
    fig.savefig(os.path.join(out, "plate_sweep_python.png"), dpi=120)
    print(lines[-1])


if __name__ == "__main__":
    main()
