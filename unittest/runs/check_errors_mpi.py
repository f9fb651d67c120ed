#!/usr/bin/python3
"""Failures that only show in parallel: a partner that has left the ghost region must stop the
run with a message naming the atoms and comm_modify cutoff, not drop the partner.
Usage: check_errors_mpi.py <mpirun> <lmp>"""
import os
import subprocess
import sys
import tempfile

os.environ.setdefault("OMPI_ALLOW_RUN_AS_ROOT", "1")
os.environ.setdefault("OMPI_ALLOW_RUN_AS_ROOT_CONFIRM", "1")
mpirun, lmp = sys.argv[1], os.path.abspath(sys.argv[2])

STRETCHED = """
units si
atom_style csph
boundary f f f
lattice sc 1.0
processors 2 1 1
region box block -1 37.4 -1 5 -1 5 units box
create_box 1 box
region body block -0.5 11.5 -0.5 3.5 -0.5 3.5 units box
create_atoms 1 region body
set group all volume 1.0
set group all mass 1000.0
pair_style csph/tlsph
pair_coeff * * neohookean mu 1e5 kappa 1e6 support 2.0
run 0
# stretch the body threefold along x: the process boundary (x = 18.2) falls just past the
# particle at x = 18, whose partner at x = 21 is then beyond the ghost cutoff 2 of that process
displace_atoms all ramp x 0.0 22.0 x 0.0 11.0 units box
run 0
"""

with tempfile.TemporaryDirectory() as scratch:
    script = os.path.join(scratch, "in.stretched")
    with open(script, "w") as out:
        out.write(STRETCHED)
    run = subprocess.run([mpirun, "--oversubscribe", "-np", "2", lmp, "-in", script, "-log",
                          "none", "-nocite"], cwd=scratch, capture_output=True, text=True)
output = run.stdout + run.stderr
expected = ["is missing at step", "raise it with comm_modify cutoff"]
missing = [text for text in expected if text not in output]
print(f"exit code {run.returncode}; error lines: "
      + " | ".join(line for line in output.splitlines() if "ERROR" in line))
if run.returncode == 0 or missing:
    print(f"expected a failing run with {expected}; missing {missing}\n{output[-3000:]}")
    sys.exit(1)
print("parallel errors: all checks passed")
