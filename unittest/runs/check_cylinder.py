#!/usr/bin/python3
"""A short bending cylinder (examples/cylinder, 13 layers) must give the same tip history and
final state on 1, 2 and 4 MPI ranks, continue from a restart file exactly as without one, and
give the same tip displacement magnitude when the whole body is rotated (frame invariance).
Usage: check_cylinder.py <mpirun> <lmp> <examples/cylinder> <in.cylinder_continue>"""
import math
import os
import subprocess
import sys
import tempfile

os.environ.setdefault("OMPI_ALLOW_RUN_AS_ROOT", "1")
os.environ.setdefault("OMPI_ALLOW_RUN_AS_ROOT_CONFIRM", "1")
mpirun = sys.argv[1]
lmp, folder, continuation = (os.path.abspath(p) for p in sys.argv[2:5])
os.environ.setdefault("LAMMPS_POTENTIALS", os.path.join(folder, "..", "..", "potentials"))
STEPS = 300


def lammps(ranks, script, scratch, **variables):
    command = [mpirun, "--oversubscribe", "-np", str(ranks), lmp, "-in", script, "-log", "none",
               "-screen", "none", "-nocite", "-var", "shared",
               os.path.join(os.path.dirname(script), "bending.shared")]
    for name, value in variables.items():
        command += ["-var", name, str(value)]
    subprocess.run(command, cwd=scratch, check=True)


def tip_history(path):
    with open(path) as table:
        return [[float(v) for v in line.split()[1:6]] for line in table if line[0] != "#"]


def final_state(path):
    with open(path) as dump:
        lines = dump.read().split("ITEM: ATOMS")[1].strip().splitlines()[1:]
    return {int(w[0]): [float(v) for v in w[1:]] for w in (line.split() for line in lines)}


def largest_difference(a, b):
    return max(abs(x - y) for key in a for x, y in zip(a[key], b[key]))


failures = []
STYLES = {"tl": "csph/tlsph", "tl_plain": "csph/tlsph hourglass 0",
          # every row rebuilt at every update, so that rebuilt rows cross ranks and restarts
          "ul": "csph/ulsph update 3 gradient direct distortion 0",
          # rare updates take their partners from a list built only at the updates
          "ul20": "csph/ulsph update 20 gradient direct distortion 0",
          "ul_paper": "csph/ulsph update 3 gradient incremental hourglass 0",
          "sul": "csph/ulsph update 3 gradient incremental eta 0.3",
          "sul_local": "csph/ulsph update 3 gradient incremental eta 0.3 hframe local",
          "sul20": "csph/ulsph update 20 gradient incremental eta 1.0"}


def check_style(label, style, scratch):
    """rank counts, restart and rotation for one pair style; rotation of the stabilised form
    with h fixed in the laboratory frame (the paper's reading) is reported, not required"""
    print(f"--- {label}: pair_style {style}")
    script = os.path.join(folder, "in.cylinder")
    for ranks in (1, 2, 4):
        lammps(ranks, script, scratch, data="straight.data", steps=STEPS, out=f"np{ranks}",
               final=f"np{ranks}.dump", pair=style)
    serial_tip = tip_history(os.path.join(scratch, "np1.tip.dat"))
    serial = final_state(os.path.join(scratch, "np1.dump"))
    tip_scale = max(row[4] for row in serial_tip)
    for ranks in (2, 4):
        tip = tip_history(os.path.join(scratch, f"np{ranks}.tip.dat"))
        tip_error = max(abs(x - y) for r, s in zip(serial_tip, tip) for x, y in zip(r, s))
        state_error = largest_difference(serial, final_state(os.path.join(scratch,
                                                                          f"np{ranks}.dump")))
        print(f"{ranks} ranks vs 1: tip history {tip_error:.2e} m (max |u| {tip_scale:.3f} m), "
              f"final state {state_error:.2e}")
        if len(tip) != len(serial_tip) or tip_error > 1e-12 * max(tip_scale, 1.0):
            failures.append(f"{label}: tip history on {ranks} ranks differs by {tip_error}")
        if state_error > 1e-10:
            failures.append(f"{label}: final state on {ranks} ranks differs by {state_error}")

    lammps(1, script, scratch, data="straight.data", steps=STEPS // 2, out="first",
           save="half.restart", pair=style)
    lammps(2, continuation, scratch, restart="half.restart", upto=STEPS, final="continued.dump")
    restart_error = largest_difference(serial, final_state(os.path.join(scratch,
                                                                        "continued.dump")))
    print(f"restart at step {STEPS // 2} (continued on 2 ranks) vs uninterrupted: "
          f"{restart_error:.2e}")
    if restart_error > 1e-10:
        failures.append(f"{label}: restart continuation differs by {restart_error}")

    cz, sz = math.cos(math.radians(30)), math.sin(math.radians(30))
    cx, sx = math.cos(math.radians(20)), math.sin(math.radians(20))
    lammps(1, script, scratch, data="rotated.data", steps=STEPS, out="rotated",
           vx=1.88 * cz, vy=1.88 * sz * cx, vz=1.88 * sz * sx, pair=style)
    rotated_tip = tip_history(os.path.join(scratch, "rotated.tip.dat"))
    rotation_error = max(abs(r[4] - s[4]) for r, s in zip(serial_tip, rotated_tip))
    print(f"rotated 30 deg about z, 20 deg about x: largest |u_tip| difference "
          f"{rotation_error:.2e} m of {tip_scale:.3f} m")
    lab_frame_h = "eta" in style and "hframe local" not in style
    if rotation_error > 1e-9 * tip_scale and not lab_frame_h:
        failures.append(f"{label}: rotated cylinder tip magnitude differs by {rotation_error}")


with tempfile.TemporaryDirectory() as scratch:
    maker = os.path.join(folder, "make_cylinder.py")
    for name, extra in (("straight", []), ("rotated", ["--rotate", "30", "20"])):
        subprocess.run(["/usr/bin/python3", maker, "--length", "0.972",
                        os.path.join(scratch, f"{name}.data")] + extra, check=True,
                       capture_output=True)
    for label, style in STYLES.items():
        check_style(label, style, scratch)

print("\n".join(failures) if failures else "cylinder: all checks passed")
sys.exit(1 if failures else 0)
