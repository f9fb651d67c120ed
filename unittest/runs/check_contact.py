#!/usr/bin/python3
"""pair_style csph/contact on the colliding rings (examples/rings/in.rings, coarse: 2 mm
spacing), run into the contact (2.5 ms): 1, 2 and 4 MPI ranks give the same positions and
velocities to round-off; a run stopped at 1.2 ms, written to a restart and continued
(unittest/runs/in.rings_continue) ends where the uninterrupted run ends; the updated Lagrangian
(every stencil rebuilt every 20 steps) and -sf omp with 2 threads run the same contact; the
total energy is conserved to 1e-3 in all of them.
Usage: check_contact.py <mpirun> <lmp> <in.rings> <in.rings_continue>"""
import os
import re
import subprocess
import sys
import tempfile

os.environ.setdefault("OMPI_ALLOW_RUN_AS_ROOT", "1")
os.environ.setdefault("OMPI_ALLOW_RUN_AS_ROOT_CONFIRM", "1")
mpirun = sys.argv[1]
lmp, rings, resume = (os.path.abspath(p) for p in sys.argv[2:5])
NUMBER = r"([-+0-9.eE]+)"
INITIAL = re.compile(rf"CSPH rings: ring speed {NUMBER} m/s, initial energy {NUMBER} J/m")
FINAL = re.compile(rf"CSPH rings: final energy {NUMBER} J/m")
END = 2.5e-3
GEOMETRY = os.path.join(os.path.dirname(rings), "rings.geometry")


def launch(scratch, name, script, ranks=1, threads=0, **variables):
    command = [mpirun, "--oversubscribe", "-np", str(ranks), "-x",
               f"OMP_NUM_THREADS={max(threads, 1)}", lmp, "-in", script, "-var", "out", name,
               "-log", name + ".log", "-screen", "none", "-nocite"]
    if threads:
        command += ["-sf", "omp", "-pk", "omp", str(threads)]
    for key, value in variables.items():
        command += ["-var", key, str(value)]
    subprocess.run(command, cwd=scratch, check=True)
    lines = open(os.path.join(scratch, name + ".final.dump")).read().split("ITEM: ATOMS")[1]
    return {int(w[0]): [float(v) for v in w[2:]] for w in
            (line.split() for line in lines.strip().splitlines()[1:])}


def run(scratch, name, ranks=1, threads=0, **variables):
    state = launch(scratch, name, rings, ranks, threads, dx=0.002, tend=END, geometry=GEOMETRY,
                   **variables)
    log = open(os.path.join(scratch, name + ".log")).read()
    initial = float(INITIAL.search(log).group(2))
    final = float(FINAL.search(log).group(1))
    touching = max(float(line.split()[6]) for line in
                   open(os.path.join(scratch, name + ".energy.dat")) if not line.startswith("#"))
    return state, abs(final - initial) / initial, touching


def difference(a, b):
    return max(abs(x - y) for key in a for x, y in zip(a[key], b[key]))


failures = []
with tempfile.TemporaryDirectory() as scratch:
    serial, balance, touching = run(scratch, "serial")
    print(f"serial: energy balance {balance:.2e}, at most {touching:.0f} touching pairs")
    if touching < 3:
        failures.append(f"the rings hardly touch ({touching} pairs): the check exercises nothing")
    if balance > 1e-3:
        failures.append(f"energy balance {balance:.2e} above 1e-3")
    for ranks in (2, 4):
        parallel, _, _ = run(scratch, f"np{ranks}", ranks=ranks)
        gap = difference(serial, parallel)
        print(f"{ranks} ranks against 1: largest difference {gap:.2e}")
        if gap > 1e-9:
            failures.append(f"{ranks} ranks differ from 1 by {gap}")
    launch(scratch, "first", rings, dx=0.002, tend=1.2e-3, restart=1, geometry=GEOMETRY)
    resumed = launch(scratch, "resumed", resume, restart_file="first.restart", tend=END)
    gap = difference(serial, resumed)
    print(f"restart at 1.2 ms against the uninterrupted run: largest difference {gap:.2e}")
    if gap > 1e-9:
        failures.append(f"the restarted run differs by {gap}")
    for label, extra in (("ulsph update 20", {"body": "csph/ulsph", "settings": "update 20"}),
                         ("tlsph -sf omp, 2 threads", {"threads": 2})):
        threads = extra.pop("threads", 0)
        state, balance, touching = run(scratch, label.split()[0] + str(threads), threads=threads,
                                       **extra)
        print(f"{label}: energy balance {balance:.2e}, at most {touching:.0f} touching pairs, "
              f"largest difference from csph/tlsph {difference(serial, state):.2e}")
        if balance > 1e-3 or touching < 3:
            failures.append(f"{label}: energy balance {balance:.2e}, {touching} touching pairs")
        if threads and difference(serial, state) > 1e-9:
            failures.append(f"{label}: threads differ from serial by {difference(serial, state)}")
print("\n".join(failures) if failures else "contact: all checks passed")
sys.exit(1 if failures else 0)
