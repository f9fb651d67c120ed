#!/usr/bin/python3
"""Runs in.rank_invariance on 1, 2 and 4 MPI ranks and requires the same final positions and
velocities to round-off, with the elastic body and with a J2-plastic one (whose state migrates
with its particles).  Usage: check_rank_invariance.py <mpirun> <lmp> <input>"""
import os
import subprocess
import sys
import tempfile

# Open MPI refuses root (CI runs as root) unless told twice
os.environ.setdefault("OMPI_ALLOW_RUN_AS_ROOT", "1")
os.environ.setdefault("OMPI_ALLOW_RUN_AS_ROOT_CONFIRM", "1")
mpirun = sys.argv[1]
lmp, script = (os.path.abspath(p) for p in sys.argv[2:4])


MATERIALS = {"elastic": "neohookean mu 1.0e5 kappa 1.0e6",
             "plastic": "j2 mu 1.0e5 kappa 1.0e6 yield 200.0 hardening 1.0e3"}


def final_state(ranks, scratch, material):
    out = os.path.join(scratch, f"final{ranks}.dump")
    subprocess.run([mpirun, "--oversubscribe", "-np", str(ranks), lmp, "-in", script, "-var",
                    "out", out, "-var", "material", MATERIALS[material], "-log", "none",
                    "-screen", "none", "-nocite"], cwd=scratch, check=True)
    with open(out) as dump:
        lines = dump.read().split("ITEM: ATOMS")[1].strip().splitlines()[1:]
    # key: the reference position (lattice site), the same atom whatever its ID
    return {tuple(round(float(v), 6) for v in w[:3]): [float(v) for v in w[3:]]
            for w in (line.split() for line in lines)}


failures = []
for material in MATERIALS:
    with tempfile.TemporaryDirectory() as scratch:
        states = {ranks: final_state(ranks, scratch, material) for ranks in (1, 2, 4)}
    serial = states[1]
    scale = max(abs(v) for values in serial.values() for v in values)
    for ranks in (2, 4):
        if set(states[ranks]) != set(serial):
            failures.append(f"{material}, {ranks} ranks: atoms differ")
            continue
        worst = max(abs(a - b) for i in serial for a, b in zip(serial[i], states[ranks][i]))
        moved = max(abs(a - b) for i in serial
                    for a, b in zip(serial[i][:3], states[ranks][i][:3]))
        print(f"{material}, {ranks} ranks vs 1: largest difference {worst:.3e} (positions "
              f"{moved:.3e}), scale {scale:.3e}")
        if worst > 1.0e-10 * scale:
            failures.append(f"{material}: {ranks} ranks differ from 1 rank by {worst}")
print("\n".join(failures) if failures else "rank invariance: all checks passed")
sys.exit(1 if failures else 0)
