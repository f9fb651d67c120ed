#!/usr/bin/python3
"""CSPH from LAMMPS's Python module: the 1-D bar of examples/bar1d run through `lammps()`, its
free-end history read back with extract_fix into numpy and compared here with the analytic
solution of the wave equation (computed in numpy, not by the input): the rms error must be
below the bound of check_bar1d.py at 40 particles and fall at 80, and the energy must stay put.
Usage: check_python.py <examples/bar1d>  (with the lammps module and liblammps.so on the paths,
as tools/csph python or the ctest environment set them)"""
import os
import sys
import tempfile

import numpy as np
from lammps import LMP_STYLE_GLOBAL, LMP_TYPE_ARRAY, lammps

from check_bar1d import ENERGY_BOUND, ERROR_BOUND_N40

FOLDER = os.path.abspath(sys.argv[1])
LENGTH, DENSITY, BULK, PUSH_SPEED = 1.0, 1000.0, 2.5e8, 5.0    # as in.bar1d
WAVE_SPEED = np.sqrt(BULK / DENSITY)
MAX_DISPLACEMENT = PUSH_SPEED * LENGTH / (4.0 * WAVE_SPEED)


def exact_free_end(t):
    """u_B / u_max of the bar whose right quarter starts at v0: a triangle-and-plateau wave of
    period 4 L / c."""
    s = np.mod(WAVE_SPEED * t / LENGTH, 4.0)
    return 4.0 * np.select([s < 0.25, s < 1.75, s < 2.25, s < 3.75],
                           [s, 0.25, 2.0 - s, -0.25], s - 4.0)


def bar_history(particles, scratch):
    """Time, free-end displacement and total energy of a bar run for two periods."""
    lmp = lammps(cmdargs=["-log", "none", "-screen", "none", "-nocite",
                          "-var", "N", str(particles), "-var", "periods", "0",
                          "-var", "out", os.path.join(scratch, "bar.dat"),
                          "-var", "materials", os.path.join(FOLDER, "materials.csph")])
    if not lmp.has_style("pair", "csph/tlsph"):
        sys.exit("the lammps module loaded a liblammps without CSPH")
    lmp.file(os.path.join(FOLDER, "in.bar1d"))    # set-up and run 0 (periods 0)
    steps = int(np.floor(2 * 4.0 * LENGTH / WAVE_SPEED / lmp.extract_global("dt") + 0.5))
    lmp.command("fix free_end all vector 1 v_t v_uB v_etotal")
    lmp.command(f"run {steps}")
    history = np.array([[lmp.numpy.extract_fix("free_end", LMP_STYLE_GLOBAL, LMP_TYPE_ARRAY,
                                               row, col) for col in range(3)]
                        for row in range(steps + 1)])
    lmp.close()
    return history.T


failures = []
errors = {}
with tempfile.TemporaryDirectory() as scratch:
    os.chdir(scratch)    # in.bar1d makes a folder out/ where it runs
    for particles in (40, 80):
        t, free_end, energy = bar_history(particles, scratch)
        errors[particles] = np.sqrt(np.mean((free_end / MAX_DISPLACEMENT - exact_free_end(t))**2))
        energy_change = (energy[-1] - energy[0]) / energy[0]
        print(f"N {particles}: {len(t)} rows through extract_fix, rms(u_B - exact)/u_max "
              f"{errors[particles]:.4f}, energy change {energy_change:+.3e}")
        if not abs(energy_change) < ENERGY_BOUND:
            failures.append(f"energy change {energy_change} at N={particles} exceeds "
                            f"{ENERGY_BOUND}")
if not errors[40] < ERROR_BOUND_N40:
    failures.append(f"rms error at N=40 is {errors[40]}, expected < {ERROR_BOUND_N40}")
if not errors[80] < 0.6 * errors[40]:
    failures.append("rms error does not fall from N=40 to N=80")
if failures:
    sys.exit("\n".join(failures))
print("CSPH from Python: bar against the analytic solution OK")
