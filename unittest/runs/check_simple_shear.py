#!/usr/bin/python3
"""The flow stress of plastic shear against its exact value, on examples/simple_shear: a J2
layer without hardening (G/k = 100, nu = 0.49, 20 x 20 particles) sheared to gamma = 1 between
two walls, the top one free along y. Past yield the shear stress is k and the incompressible
layer keeps its height. csph/tlsph and csph/ulsph with the yield-limited hourglass energy
(update 20, hourglass/yield 0.1): the mean shear stress over gamma >= 0.5 within 1 % (TL) and
2 % (UL) of k, its largest departure there within 3 % (TL) and 6 % (UL), the height within 0.1 %.
(The default csph/ulsph is 3.6 % above k at gamma = 1 and compacts the layer by 0.34 %; it is
measured, not checked, by the benchmark scene flow.)
Usage: check_simple_shear.py <lmp> <examples/simple_shear>"""
import os
import subprocess
import sys
import tempfile

lmp, folder = (os.path.abspath(p) for p in sys.argv[1:3])
sys.path.insert(0, folder)
import analyse_shear    # noqa: E402

CASES = [("csph/tlsph", 0.01, 0.03), ("csph/ulsph update 20 hourglass/yield 0.1", 0.02, 0.06)]
HEIGHT = 1e-3
failures = []

with tempfile.TemporaryDirectory() as scratch:
    data = os.path.join(scratch, "layer.data")
    subprocess.run([sys.executable, os.path.join(folder, "make_layer.py"), data], check=True,
                   capture_output=True)
    for n, (pair, mean_bound, departure_bound) in enumerate(CASES):
        out = os.path.join(scratch, f"shear_{n}")
        subprocess.run([lmp, "-in", os.path.join(folder, "in.simple_shear"), "-log", "none",
                        "-nocite", "-var", "data", data, "-var", "pair", pair, "-var", "gamma",
                        "1.0", "-var", "out", out], cwd=scratch, check=True,
                       capture_output=True, text=True)
        s = analyse_shear.summary(out)
        print(f"{pair}: gamma {s['shear']:.2f}, tau/k {s['tau']:.4f} (largest departure "
              f"{s['tau_departure']:.4f}), height {s['height']:+.2e}")
        if not s["shear"] >= 0.999:
            failures.append(f"{pair}: reached gamma {s['shear']:.3f} of 1")
        if not abs(s["tau"] - 1.0) <= mean_bound:
            failures.append(f"{pair}: tau/k {s['tau']:.4f} beyond 1 +/- {mean_bound}")
        if not s["tau_departure"] <= departure_bound:
            failures.append(f"{pair}: tau/k departs by {s['tau_departure']:.4f} > "
                            f"{departure_bound}")
        if not abs(s["height"]) <= HEIGHT:
            failures.append(f"{pair}: height changed by {s['height']:+.2e} > {HEIGHT}")

if failures:
    print("FAILED:\n  " + "\n  ".join(failures))
    sys.exit(1)
print("simple shear: flow stress and volume as exact")
