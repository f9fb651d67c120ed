#!/usr/bin/python3
"""No locking (issue 27), on the coarse spacings of examples/tube and examples/cook_membrane:
- the thick-walled tube, 10 rings across, inner ring driven, J2 without hardening, G/k = 100,
  against the finite-strain radial solution of the same material (tube_reference.py): at
  nu = 0.3 and 0.49 the collapse pressure within 0.5 %, u_a/a where p reaches 1.3 k within
  2 %, the elastic stiffness within 2 %, the energy balance within 1e-3; at nu = 0.4999
  (elastic) the stiffness error no more than 0.5 % above nu = 0.3's (a locking discretisation
  stiffens as kappa/mu grows: driven by a rigid wall half a spacing inside the material, the
  same tube is 7.8 % stiffer at 0.4999 against 1.6 % at 0.3);
- Cook's membrane, 16 columns (187 particles), kappa/mu = 5000: the top corner within 1.5 % of
  6.931 mm, the mixed finite-element solution of cook_reference.py (Taylor-Hood, 6.8741 /
  6.9043 / 6.9185 mm on 16 / 32 / 64 grids) extrapolated (Richardson, order 1.09).
Usage: check_locking.py <lmp> <examples>"""
import os
import subprocess
import sys
import tempfile

lmp, examples = (os.path.abspath(p) for p in sys.argv[1:3])
sys.path.insert(0, os.path.join(examples, "tube"))
import analyse_tube    # noqa: E402

COOK_REFERENCE = 6.931
failures = []


def lammps(scratch, folder, script, *variables):
    args = [lmp, "-in", os.path.join(examples, folder, script), "-log", "none", "-nocite"]
    for name, value in zip(variables[::2], variables[1::2]):
        args += ["-var", name, str(value)]
    subprocess.run(args, cwd=scratch, check=True, capture_output=True, text=True)


def tube(scratch, nu, elastic=False):
    data = os.path.join(scratch, "tube.data")
    if not os.path.exists(data):
        subprocess.run([sys.executable, os.path.join(examples, "tube", "make_tube.py"),
                        "--layout", "nodes", "--across", "10", data], check=True,
                       capture_output=True)
    out = os.path.join(scratch, f"tube_{nu}{'_elastic' if elastic else ''}")
    extra = ("umax", 0.004, "load_time", 0.02) if elastic else ()
    lammps(scratch, "tube", "in.tube", "data", data, "across", 10, "nu", nu, "out", out,
           "drive_file", os.path.join(examples, "tube", "tube_ring.drive"), *extra)
    s = analyse_tube.summary(out + ".dat", nu)
    if elastic:
        print(f"tube nu = {nu} (elastic): stiffness {s['elastic']:+.2%}")
    else:
        print(f"tube nu = {nu}: collapse {s['collapse']:.4f} k "
              f"({s['collapse_vs_reference']:+.2%}), u_a/a at 1.3 k {s['expansion']:.5f} "
              f"({s['expansion_vs_reference']:+.2%}), elastic {s['elastic']:+.2%}, "
              f"energy balance {s['balance']:.1e}")
    return s


def check(value, bound, what):
    if not abs(value) <= bound:
        failures.append(f"{what}: {value:+.3%} exceeds {bound:.1%}")


with tempfile.TemporaryDirectory() as scratch:
    errors = {}
    for nu in (0.3, 0.49):
        s = tube(scratch, nu)
        check(s["collapse_vs_reference"], 0.005, f"tube nu = {nu}: collapse pressure")
        check(s["expansion_vs_reference"], 0.02, f"tube nu = {nu}: expansion at 1.3 k")
        check(s["elastic"], 0.02, f"tube nu = {nu}: elastic stiffness")
        check(s["balance"], 1e-3, f"tube nu = {nu}: energy balance")
        errors[nu] = s["elastic"]
    incompressible = tube(scratch, 0.4999, elastic=True)["elastic"]
    check(max(0.0, incompressible - errors[0.3]), 0.005,
          "tube: stiffening from nu = 0.3 to 0.4999")
    cook = os.path.join(scratch, "cook.data")
    subprocess.run([sys.executable, os.path.join(examples, "cook_membrane", "make_cook.py"),
                    "--across", "16", cook], check=True, capture_output=True)
    out = os.path.join(scratch, "cook")
    lammps(scratch, "cook_membrane", "in.cook", "data", cook, "across", 16, "out", out)
    with open(out + ".dat") as f:
        tip = float([line.split() for line in f if not line.startswith("#")][-1][2])
    print(f"Cook's membrane, 16 columns: top corner {tip:.4f} mm "
          f"({tip / COOK_REFERENCE - 1.0:+.2%} against {COOK_REFERENCE} mm)")
    check(tip / COOK_REFERENCE - 1.0, 0.015, "Cook's membrane: top corner")
print("\n".join(failures) if failures else "locking: all checks passed")
sys.exit(1 if failures else 0)
