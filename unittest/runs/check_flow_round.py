#!/usr/bin/python3
"""The flow round a disc (examples/flow_round) with the convected updated Lagrangian, small and
short (D/dx = 6, a 5 D block, rho V^2 / k = 0.04, 0.2 D of travel: the set-up, and plastic flow
with every stencil rebuilt every 20 steps): the same final positions, velocities and plastic
strains on 1, 2 and 4 MPI ranks to round-off, and a run continued from a restart file written
half-way equal to the straight run.  Usage: check_flow_round.py <mpirun> <lmp> <examples/flow_round>"""
import os
import re
import subprocess
import sys
import tempfile

os.environ.setdefault("OMPI_ALLOW_RUN_AS_ROOT", "1")
os.environ.setdefault("OMPI_ALLOW_RUN_AS_ROOT_CONFIRM", "1")
mpirun = sys.argv[1]
lmp, folder = (os.path.abspath(p) for p in sys.argv[2:4])
SCENE = ["-var", "nd", "6", "-var", "width", "5.0", "-var", "start", "-0.5", "-var", "quasi",
         "0.04", "-var", "shared", os.path.join(folder, "flow_round.shared")]


def run(ranks, scratch, name, *extra):
    subprocess.run([mpirun, "--oversubscribe", "-np", str(ranks), lmp, "-in",
                    os.path.join(folder, "in.flow_round"), "-var", "data", "block.data",
                    "-var", "out", name, "-log", f"log.{name}", "-screen", "none", "-nocite"]
                   + SCENE + list(extra), cwd=scratch, check=True)
    with open(os.path.join(scratch, f"log.{name}")) as log:
        text = log.read()
    rebuilt = re.findall(r"reference updates in this run \(.*\), (\d+) rows rebuilt", text)
    if not rebuilt or int(rebuilt[-1]) == 0:
        sys.exit(f"{name}: the run rebuilt no stencil")


def state(path):
    with open(path) as dump:
        rows = dump.read().split("ITEM: ATOMS")[1].strip().splitlines()[1:]
    return {int(w[0]): [float(v) for v in w[1:]] for w in (line.split() for line in rows)}


def compare(label, reference, other, failures):
    scale = max(abs(v) for values in reference.values() for v in values[:2])
    worst = max(abs(a - b) for i in reference for a, b in zip(reference[i], other[i]))
    print(f"{label}: largest difference {worst:.3e} (positions scale {scale:.3e})")
    if set(reference) != set(other) or worst > 1.0e-9 * scale:
        failures.append(f"{label} differs by {worst}")


def main():
    failures = []
    with tempfile.TemporaryDirectory() as scratch:
        subprocess.run(["/usr/bin/python3", os.path.join(folder, "make_block.py"), "--resolution",
                        "6", "--width", "5", "--start", "-0.5", "block.data"], cwd=scratch,
                       check=True, stdout=subprocess.DEVNULL)
        for ranks in (1, 2, 4):
            run(ranks, scratch, f"ranks{ranks}", "-var", "travel", "0.2", "-var", "final",
                f"final{ranks}.dump")
        serial = state(os.path.join(scratch, "final1.dump"))
        for ranks in (2, 4):
            compare(f"{ranks} ranks vs 1", serial,
                    state(os.path.join(scratch, f"final{ranks}.dump")), failures)
        run(2, scratch, "first", "-var", "travel", "0.1", "-var", "save", "half.restart",
            "-var", "final", "half.dump")
        run(2, scratch, "second", "-var", "travel", "0.2", "-var", "restart", "half.restart",
            "-var", "final", "continued.dump")
        straight = state(os.path.join(scratch, "final2.dump"))
        compare("restart vs straight (2 ranks)", straight,
                state(os.path.join(scratch, "continued.dump")), failures)
    print("\n".join(failures) if failures else "flow round: all checks passed")
    return 1 if failures else 0


if __name__ == "__main__":
    sys.exit(main())
