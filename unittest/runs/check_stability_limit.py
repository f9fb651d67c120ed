#!/usr/bin/python3
"""The stable time step that the modal analysis predicts is the one LAMMPS finds: csph_modes
gives the Courant number of fix csph/dt above which the 1-D bar of examples/bar1d is unstable
(velocity Verlet, omega_max dt = 2); the bar runs 20 periods at 3 % below it and inverts a
particle at 3 % above it, with and without the hourglass energy.
Usage: check_stability_limit.py <csph_modes> <lmp> <examples/bar1d>"""
import os
import re
import subprocess
import sys
import tempfile

modes, lmp, folder = (os.path.abspath(p) for p in sys.argv[1:4])
MARGIN = 0.03


def critical_courant(hourglass):
    text = subprocess.run([modes, "bar", "40", "--hourglass", str(hourglass)], check=True,
                          capture_output=True, text=True).stdout
    return float(re.search(r"critical Courant of fix csph/dt ([0-9.]+)", text).group(1))


def bar_survives(scratch, hourglass, courant):
    log = os.path.join(scratch, "bar.log")
    result = subprocess.run([lmp, "-in", os.path.join(folder, "in.bar1d"), "-nocite", "-screen",
                             "none", "-log", log, "-var", "N", "40", "-var", "periods", "20",
                             "-var", "courant", f"{courant:.6f}", "-var", "materials",
                             os.path.join(folder, "materials.csph"), "-var", "out",
                             os.path.join(scratch, "bar.dat"), "-var", "pair",
                             f"csph/tlsph active x hourglass {hourglass}"],
                            cwd=scratch, capture_output=True, text=True)
    text = open(log).read()
    if "is inverted or undefined" in text:
        return False
    if result.returncode != 0 or "CSPH bar1d N 40" not in text:
        sys.exit(f"bar run failed for another reason:\n{text[-2000:]}")
    return True


failures = []
with tempfile.TemporaryDirectory() as scratch:
    for hourglass in (0.0, 0.25):
        limit = critical_courant(hourglass)
        below = bar_survives(scratch, hourglass, (1.0 - MARGIN) * limit)
        above = bar_survives(scratch, hourglass, (1.0 + MARGIN) * limit)
        print(f"hourglass {hourglass}: predicted critical Courant {limit:.4f}; "
              f"{'stable' if below else 'UNSTABLE'} at -3 %, {'STABLE' if above else 'unstable'} "
              f"at +3 %")
        if not below or above:
            failures.append(f"hourglass {hourglass}: the limit is not within 3 % of {limit:.4f}")
if failures:
    sys.exit("\n".join(failures))
print("stability limit of the bar as predicted")
