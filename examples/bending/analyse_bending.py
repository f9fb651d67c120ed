#!/usr/bin/python3
"""The plane-strain bending measures of in.bending's <out>.dat against the small-strain closed
form of an incompressible, perfectly plastic section (k shear strength, H height, E' = 2 G /
(1 - nu) the plane-strain modulus): M = E' H^3 kappa / 12 up to kappa_e = 4 k / (E' H), then
M / M_p = 1 - (kappa_e / kappa)^2 / 3, M_p = k H^2 / 2 the limit moment. Reports M / M_p at the
last curvature (the mean of the two ends) and its error against the closed form, the same error
at 2 kappa_e (elastic core and plastic skin: 11/12 M_p), and the energy balance (kinetic +
potential + plastic work - work of the ends) / work. The elastic range itself is passed early in
the smooth start, where the beam's inertia still shows (a few %), so it is not measured here.

Usage: analyse_bending.py OUT LABEL=FILE.dat:NU[:G/k] ...   writes OUT.md
"""
import sys

import numpy as np

K_SHEAR, HEIGHT, LENGTH = 1.0e4, 0.01, 0.04


def closed_form(curvature_h, nu, rigidity):
    """M / M_p at kappa H"""
    modulus = 2.0 * rigidity * K_SHEAR / (1.0 - nu)
    elastic_limit = 4.0 * K_SHEAR / modulus    # kappa_e H
    ratio = np.asarray(curvature_h) / elastic_limit
    plastic = 1.0 - 1.0 / (3.0 * np.maximum(ratio, 1.0) ** 2)
    return np.where(ratio <= 1.0, 2.0 / 3.0 * ratio, plastic)


def summary(path, nu, rigidity=1000.0):
    data = np.loadtxt(path, comments="#", ndmin=2)
    curvature, moment = data[:, 2], 0.5 * (data[:, 3] + data[:, 4])
    kinetic, potential, plastic = data[:, 5], data[:, 6], data[:, 7]
    moment_p = 0.5 * K_SHEAR * HEIGHT ** 2
    work = np.concatenate([[0.0], np.cumsum(0.5 * (moment[1:] + moment[:-1]) * moment_p
                                            * LENGTH / HEIGHT * np.diff(curvature))])
    limit = 4.0 * K_SHEAR * (1.0 - nu) / (2.0 * rigidity * K_SHEAR)    # kappa_e H
    twice = float(np.interp(2.0 * limit, curvature, moment))
    return dict(curvature=float(curvature[-1]), moment=float(moment[-1]),
                moment_vs_closed_form=float(moment[-1] / closed_form(curvature[-1], nu, rigidity)
                                            - 1.0),
                ends_differ=float(abs(data[-1, 3] - data[-1, 4])),
                twice_elastic=twice / float(closed_form(2.0 * limit, nu, rigidity)) - 1.0,
                balance=float((kinetic[-1] + potential[-1] + plastic[-1] - work[-1]) / work[-1]))


def main():
    lines = ["| run | nu | kappa H | M / M_p | vs closed form | at 2 kappa_e, vs closed form | "
             "energy balance |",
             "|---|---:|---:|---:|---:|---:|---:|"]
    for arg in sys.argv[2:]:
        label, rest = arg.split("=", 1)
        path, nu, *rigidity = rest.split(":")
        s = summary(path, float(nu), float(rigidity[0]) if rigidity else 1000.0)
        lines.append(f"| {label} | {nu} | {s['curvature']:.4f} | {s['moment']:.4f} | "
                     f"{s['moment_vs_closed_form']:+.2%} | {s['twice_elastic']:+.2%} | "
                     f"{s['balance']:+.1e} |")
    text = "\n".join(lines) + "\n"
    with open(sys.argv[1] + ".md", "w") as f:
        f.write(text)
    print(text)


if __name__ == "__main__":
    main()
