#!/usr/bin/python3
"""The 1-D bar of examples/bar1d against its analytic solution: the rms error of the free-end
displacement must be small at 40 particles and fall with resolution, and the total energy
must stay put; hourglass control must not cost accuracy, and the paper's comparison of the
updated Lagrangian forms must come out.  Usage: check_bar1d.py <lmp> <examples/bar1d>
bar() and the bounds serve other checks of the bar too (check_stock_tree.py imports them)."""
import os
import re
import subprocess
import sys
import tempfile

LINE = re.compile(r"CSPH bar1d N (\d+): rms\(u_B - exact\)/u_max = ([0-9.eE+-]+) .* energy "
                  r"change ([0-9.eE+-]+)")
# rms(u_B - exact)/u_max of the total Lagrangian bar at 40 particles (the prototype had 0.074)
ERROR_BOUND_N40 = 0.09
# |energy change| / initial energy over the run
ENERGY_BOUND = 3.0e-3


def bar(lmp, folder, n, pair, scratch, options=(), output=None):
    """(rms error, energy change) of one run of folder/in.bar1d at n particles; options: more
    arguments of lmp (e.g. -sf omp), output: a list that gets lmp's screen output"""
    run = subprocess.run([lmp, "-in", os.path.join(folder, "in.bar1d"), "-var", "N", str(n),
                          "-var", "pair", pair, "-var", "out", os.path.join(scratch, "bar.dat"),
                          "-log", "none", "-nocite", *options], cwd=scratch,
                         capture_output=True, text=True, check=True)
    if output is not None:
        output.append(run.stdout)
    match = LINE.search(run.stdout)
    if not match:
        sys.exit(f"no result line in the output of N={n}, {pair}:\n{run.stdout[-2000:]}")
    return float(match.group(2)), float(match.group(3))


def run_all(lmp, folder):
    """TL with and without hourglass control at 40, 80, 160 particles; the UL forms at 40"""
    results, plain, forms = {}, {}, {}
    with tempfile.TemporaryDirectory() as scratch:
        for n in (40, 80, 160):
            results[n] = bar(lmp, folder, n, "csph/tlsph active x", scratch)
            plain[n] = bar(lmp, folder, n, "csph/tlsph active x hourglass 0", scratch)
            print(f"TL N {n:4d}: rms error {results[n][0]:.4f}, energy change "
                  f"{results[n][1]:+.3e}; without hourglass control {plain[n][0]:.4f}, "
                  f"{plain[n][1]:+.3e}")
        for name, pair in (("direct", "update 3 gradient direct"), ("convected", "update 3"),
                           ("standard", "update 3 gradient incremental hourglass 0"),
                           ("stabilised", "update 3 gradient incremental eta 0.3")):
            forms[name] = bar(lmp, folder, 40, f"csph/ulsph active x {pair}", scratch)
    print(f"UL (direct) every 3 steps, N 40: rms error {forms['direct'][0]:.4f}, energy change "
          f"{forms['direct'][1]:+.3e}")
    print(f"UL (convected, the default) every 3 steps, N 40: rms error "
          f"{forms['convected'][0]:.4f}, energy change {forms['convected'][1]:+.3e}")
    print(f"paper's standard UL every 3 steps, N 40: rms error {forms['standard'][0]:.4f}, "
          f"energy change {forms['standard'][1]:+.3e}")
    print(f"paper's stabilised UL (eta 0.3), N 40: rms error {forms['stabilised'][0]:.4f}, "
          f"energy change {forms['stabilised'][1]:+.3e}")
    return results, plain, forms


def tl_failures(results, plain):
    failures = []
    if not results[40][0] < ERROR_BOUND_N40:
        failures.append(f"rms error at N=40 is {results[40][0]}, expected < {ERROR_BOUND_N40} "
                        f"(prototype 0.074)")
    for coarse, fine in ((40, 80), (80, 160)):
        if not results[fine][0] < 0.6 * results[coarse][0]:
            failures.append(f"rms error does not fall from N={coarse} to N={fine}")
        if not abs(results[fine][1]) < abs(results[coarse][1]):
            failures.append(f"energy change does not fall from N={coarse} to N={fine}")
    for n, (error, drift) in results.items():
        if not abs(drift) < ENERGY_BOUND:
            failures.append(f"energy change {drift} at N={n} exceeds {ENERGY_BOUND}")
        if not error < 1.1 * plain[n][0]:
            failures.append(f"hourglass control raises the error at N={n}: {error} against "
                            f"{plain[n][0]} without")
    return failures


def ul_failures(results, plain, forms):
    failures = []
    direct, convected = forms["direct"], forms["convected"]
    standard, stabilised = forms["standard"], forms["stabilised"]
    if not abs(direct[0] - results[40][0]) < 1.0e-4:
        failures.append(f"direct UL rms error {direct[0]} differs from TL {results[40][0]}")
    # every stencil rebuilt every 3 steps: the convected form follows TL
    if not abs(convected[0] - results[40][0]) < 1.0e-3 or not abs(convected[1]) < ENERGY_BOUND:
        failures.append(f"convected UL rms error {convected[0]} (energy change {convected[1]}) "
                        f"differs from TL {results[40][0]}")
    # the paper's result: zero-energy modes spoil the standard updated Lagrangian form, the
    # stabilised one matches the total Lagrangian one
    if not standard[0] > 1.0:
        failures.append(f"standard UL rms error {standard[0]} is not spoiled (> 1) as expected")
    if not abs(stabilised[0] - plain[40][0]) < 0.01:
        failures.append(f"stabilised UL rms error {stabilised[0]} differs from TL {plain[40][0]}")
    if not abs(stabilised[1]) < ENERGY_BOUND:
        failures.append(f"stabilised UL energy change {stabilised[1]} exceeds {ENERGY_BOUND}")
    return failures


def main():
    lmp, folder = (os.path.abspath(p) for p in sys.argv[1:3])
    os.environ.setdefault("LAMMPS_POTENTIALS", os.path.join(folder, "..", "..", "potentials"))
    results, plain, forms = run_all(lmp, folder)
    failures = tl_failures(results, plain) + ul_failures(results, plain, forms)
    print("\n".join(failures) if failures else "bar1d: all checks passed")
    return 1 if failures else 0


if __name__ == "__main__":
    sys.exit(main())
