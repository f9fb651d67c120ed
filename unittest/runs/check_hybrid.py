#!/usr/bin/python3
"""A CSPH body under pair_style hybrid with a Lennard-Jones wall (unittest/runs/in.hybrid):
before contact the body moves exactly as with csph/tlsph alone; it bounces off the wall
(momentum reversed); a 1-D bar (active x) hit off its axis keeps its held directions exactly;
1 and 2 MPI ranks agree. Usage: check_hybrid.py <mpirun> <lmp> <in.hybrid>"""
import os
import re
import subprocess
import sys
import tempfile

os.environ.setdefault("OMPI_ALLOW_RUN_AS_ROOT", "1")
os.environ.setdefault("OMPI_ALLOW_RUN_AS_ROOT_CONFIRM", "1")
mpirun, lmp, script = sys.argv[1], os.path.abspath(sys.argv[2]), os.path.abspath(sys.argv[3])
NUMBER = r"([-+0-9.eE]+)"
RESULT = re.compile(rf"CSPH hybrid: momentum x {NUMBER}, y spread {NUMBER}, z spread {NUMBER}")


def run(scratch, name, ranks=1, **variables):
    command = [mpirun, "--oversubscribe", "-np", str(ranks), lmp, "-in", script, "-var", "out",
               name, "-log", name + ".log", "-screen", "none", "-nocite"]
    for key, value in variables.items():
        command += ["-var", key, str(value)]
    subprocess.run(command, cwd=scratch, check=True)
    match = RESULT.search(open(os.path.join(scratch, name + ".log")).read())
    dump = open(os.path.join(scratch, name + ".dump")).read().split("ITEM: ATOMS")[1]
    state = {int(w[0]): [float(v) for v in w[1:]] for w in
             (line.split() for line in dump.strip().splitlines()[1:])}
    return [float(v) for v in match.groups()], state


def difference(a, b):
    return max(abs(x - y) for key in a for x, y in zip(a[key], b[key]))


failures = []
with tempfile.TemporaryDirectory() as scratch:
    _, alone = run(scratch, "alone", plain=1, steps=200)
    _, hybrid = run(scratch, "early", steps=200)
    early = difference(alone, hybrid)
    print(f"before contact, hybrid against csph/tlsph alone: {early:.2e}")
    if early > 1e-13:
        failures.append(f"before contact the hybrid body differs from the plain one by {early}")
    for label, extra in (("block", {}), ("bar", {"bar": 1})):
        (momentum, yspread, zspread), serial = run(scratch, label, **extra)
        (momentum2, _, _), parallel = run(scratch, label + "_np2", ranks=2, **extra)
        ranks = difference(serial, parallel)
        print(f"{label}: momentum x after the bounce {momentum:.6g} (before: positive), "
              f"2 ranks against 1: {ranks:.2e}")
        if not momentum < 0.0:
            failures.append(f"{label}: did not bounce off the wall (momentum x {momentum})")
        if ranks > 1e-10 or abs(momentum - momentum2) > 1e-8 * abs(momentum):
            failures.append(f"{label}: 2 ranks differ from 1 by {ranks}")
        if label == "bar":
            held = max(abs(state[1]) + abs(state[2]) for state in serial.values())
            print(f"bar: largest |y| + |z| of a particle (held directions) {held:.2e}")
            if held != 0.0 or yspread != 0.0 or zspread != 0.0:
                failures.append(f"bar: held directions moved by {held}")
print("\n".join(failures) if failures else "hybrid: all checks passed")
sys.exit(1 if failures else 0)
