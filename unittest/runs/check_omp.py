#!/usr/bin/python3
"""The /omp variants of the CSPH pair styles give the serial styles' results to round-off: the
deformed, spinning block of in.rank_invariance, 200 steps, with csph/tlsph and with csph/ulsph
rebuilding every stencil every 3 steps, serial against -sf omp with 2 threads on 1 and 2 MPI
ranks: final positions and velocities, the energy, the pressure, and the sums of the per-atom
energy and stress. The incremental eta form, whose passes stay serial, also runs under -sf omp.
Usage: check_omp.py <mpirun> <lmp> <in.rank_invariance>"""
import os
import re
import subprocess
import sys
import tempfile

os.environ.setdefault("OMPI_ALLOW_RUN_AS_ROOT", "1")
os.environ.setdefault("OMPI_ALLOW_RUN_AS_ROOT_CONFIRM", "1")
mpirun = sys.argv[1]
lmp, script = (os.path.abspath(p) for p in sys.argv[2:4])
FINAL = re.compile(r"^CSPH final: ([-+0-9.eE ]+)$", re.MULTILINE)


def run(scratch, name, pair, ranks=1, threads=0):
    out = os.path.join(scratch, name + ".dump")
    log = os.path.join(scratch, name + ".log")
    command = [mpirun, "--oversubscribe", "-np", str(ranks), "-x",
               f"OMP_NUM_THREADS={max(threads, 1)}", lmp, "-in", script, "-var", "out", out, "-var", "pair", pair, "-log", log,
               "-screen", "none", "-nocite"]
    if threads:
        command += ["-sf", "omp", "-pk", "omp", str(threads)]
    result = subprocess.run(command, cwd=scratch, capture_output=True, text=True)
    text = open(log).read() if os.path.exists(log) else result.stdout + result.stderr
    if result.returncode != 0:
        return None, None, text
    with open(out) as dump:
        lines = dump.read().split("ITEM: ATOMS")[1].strip().splitlines()[1:]
    state = {tuple(round(float(v), 6) for v in w[:3]): [float(v) for v in w[3:]]
             for w in (line.split() for line in lines)}
    return state, [float(v) for v in FINAL.search(text).group(1).split()], text


def difference(a, b):
    return max(abs(x - y) for key in a for x, y in zip(a[key], b[key]))


failures = []
forms = {"tlsph": "csph/tlsph", "ulsph direct d0": "csph/ulsph update 3 gradient direct distortion 0",
         "ulsph convected": "csph/ulsph update 3 gradient convected",
         "ulsph incremental eta": "csph/ulsph update 3 gradient incremental eta 1.0"}
with tempfile.TemporaryDirectory() as scratch:
    for label, pair in forms.items():
        serial, serial_sums, text = run(scratch, "serial", pair)
        if serial is None:
            sys.exit(f"serial {label} failed:\n{text[-2000:]}")
        scale = max(abs(v) for values in serial.values() for v in values)
        for ranks in (1, 2):
            state, sums, text = run(scratch, f"omp{ranks}", pair, ranks=ranks, threads=2)
            if state is None:
                failures.append(f"{label}: -sf omp on {ranks} rank(s) failed: {text[-800:]}")
                continue
            worst = difference(serial, state)
            sum_worst = max(abs(a - b) / max(abs(a), 1e-300) for a, b in zip(serial_sums, sums))
            print(f"{label}, 2 threads x {ranks} rank(s) vs serial: state {worst:.2e} (scale "
                  f"{scale:.2e}); energy, pressure, per-atom sums: largest relative {sum_worst:.2e}")
            if f"Last active /omp style is pair_style {pair.split()[0]}/omp" not in text:
                failures.append(f"{label}: the /omp style was not used")
            if worst > 1e-10 * scale or sum_worst > 1e-9:
                failures.append(f"{label}, {ranks} rank(s): differs from serial")
if failures:
    sys.exit("\n".join(failures))
print("omp variants: all checks passed")
