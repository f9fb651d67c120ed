#!/usr/bin/python3
"""The flow stress of plastic shear against its exact value, on examples/simple_shear: a J2
layer without hardening (G/k = 100, nu = 0.49, 20 x 20 particles) sheared between two walls,
the top one free along y. Past yield the shear stress is k and the incompressible layer keeps
its height. csph/tlsph and csph/ulsph with the yield-limited hourglass energy (update 20,
hourglass/yield 0.1) to gamma = 1: the mean shear stress over gamma >= 0.5 within 1 % (TL) and
2 % (UL) of k, its largest departure there within 3 % (TL) and 6 % (UL), the height within
0.1 %. The default csph/ulsph (update 20, plastic memory 0.05) to gamma = 3: the mean stress
within 6 % and its largest departure within 10 %, the height within 1 % (with the weights of
its partners lagged, as before 2026-12-25, the layer lost 2.6 % by gamma = 3). Under a normal
pressure P k on the top wall (-var confine P) the exact stress is still k and the height changes
by the elastic -P k / M only (M = K + 4 G / 3): TL at P = 32 to gamma = 1 within the bounds of
TL above, the default UL at P = 8 to gamma = 3 within its bounds above (at P = 32 it loses 11 %
of the height, examples/simple_shear/README.md).
Usage: check_simple_shear.py <lmp> <examples/simple_shear>"""
import os
import subprocess
import sys
import tempfile

lmp, folder = (os.path.abspath(p) for p in sys.argv[1:3])
sys.path.insert(0, folder)
import analyse_shear    # noqa: E402

# pair style, gamma, confinement P (over k), bounds on |mean tau/k - 1|, on its largest
# departure, on |height change - the elastic one|
CASES = [("csph/tlsph", 1.0, 0.0, 0.01, 0.03, 1e-3),
         ("csph/ulsph update 20 hourglass/yield 0.1", 1.0, 0.0, 0.02, 0.06, 1e-3),
         ("csph/ulsph update 20", 3.0, 0.0, 0.06, 0.10, 1e-2),
         ("csph/tlsph", 1.0, 32.0, 0.01, 0.03, 1e-3),
         ("csph/ulsph update 20", 3.0, 8.0, 0.06, 0.10, 1e-2)]
RIGIDITY, NU = 100.0, 0.49    # in.simple_shear's G / k and nu
BULK = 2.0 * RIGIDITY * (1.0 + NU) / (3.0 * (1.0 - 2.0 * NU))
P_WAVE = BULK + 4.0 * RIGIDITY / 3.0    # M / k
failures = []

with tempfile.TemporaryDirectory() as scratch:
    data = os.path.join(scratch, "layer.data")
    subprocess.run([sys.executable, os.path.join(folder, "make_layer.py"), data], check=True,
                   capture_output=True)
    for n, (pair, gamma, confine, mean_bound, departure_bound, height_bound) in enumerate(CASES):
        out = os.path.join(scratch, f"shear_{n}")
        subprocess.run([lmp, "-in", os.path.join(folder, "in.simple_shear"), "-log", "none",
                        "-nocite", "-var", "data", data, "-var", "pair", pair, "-var", "gamma",
                        str(gamma), "-var", "confine", str(confine), "-var", "out", out],
                       cwd=scratch, check=True, capture_output=True, text=True)
        s = analyse_shear.summary(out)
        pair = f"{pair} (confine {confine:g} k)" if confine else pair
        s["height"] += confine / P_WAVE
        print(f"{pair}: gamma {s['shear']:.2f}, tau/k {s['tau']:.4f} (largest departure "
              f"{s['tau_departure']:.4f}), height less the elastic change {s['height']:+.2e}")
        if not s["shear"] >= 0.999 * gamma:
            failures.append(f"{pair}: reached gamma {s['shear']:.3f} of {gamma}")
        if not abs(s["tau"] - 1.0) <= mean_bound:
            failures.append(f"{pair}: tau/k {s['tau']:.4f} beyond 1 +/- {mean_bound}")
        if not s["tau_departure"] <= departure_bound:
            failures.append(f"{pair}: tau/k departs by {s['tau_departure']:.4f} > "
                            f"{departure_bound}")
        if not abs(s["height"]) <= height_bound:
            failures.append(f"{pair}: height changed by {s['height']:+.2e} > {height_bound}")

if failures:
    print("FAILED:\n  " + "\n  ".join(failures))
    sys.exit(1)
print("simple shear: flow stress and volume as exact")
