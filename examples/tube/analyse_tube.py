#!/usr/bin/python3
"""The thick-walled tube's measures (in.tube's <out>.dat) against Hill's small-strain solution
and the finite-strain radial reference of tube_reference.py for the same material:
collapse = the largest pressure; expansion at 1.3 k = u_a / a where p first reaches 1.3 k;
elastic stiffness = the least-squares slope of p against u_a / a over 0.1 to 0.4 k / G (elastic
at every nu: yield starts near 0.5 k / G) against the reference's; the energy balance =
(kinetic + potential + plastic work - work of the drive) / work, at the end.

Usage: analyse_tube.py OUT LABEL=FILE.dat:NU[:G/k] ...   writes OUT.md and OUT.png (the curves
of the runs at G/k = 100)
"""
import math
import os
import sys

import numpy as np

HERE = os.path.dirname(os.path.abspath(__file__))
sys.path.insert(0, HERE)
import tube_reference    # noqa: E402

A, B, K_SHEAR = 0.01, 0.02, 1.0e4
PROBE = 1.3    # p / k of the expansion measure
_REFERENCES = {}


def reference(nu, rigidity=100.0):
    """(u_a / a, p / k) of the radial reference, computed once per (nu, G / k)"""
    if (nu, rigidity) not in _REFERENCES:
        rows = tube_reference.radial(nu, umax=3.0 / rigidity, G=rigidity * K_SHEAR,
                                     elements=200, steps=300)
        _REFERENCES[nu, rigidity] = (rows[:, 0], rows[:, 1])
    return _REFERENCES[nu, rigidity]


def first_crossing(u, p, level):
    i = int(np.argmax(p >= level))
    if p[i] < level:
        return float("nan")
    return u[i - 1] + (level - p[i - 1]) * (u[i] - u[i - 1]) / (p[i] - p[i - 1])


def elastic_slope(u, p, rigidity):
    """p / u fitted through the origin over the elastic range (averages out the ringing)"""
    elastic = (u >= 0.1 / rigidity) & (u <= 0.4 / rigidity)
    return float(np.dot(u[elastic], p[elastic]) / np.dot(u[elastic], u[elastic]))


def hill_expansion(level, rigidity):
    """u_a / a of Hill's incompressible solution where p = level k (plastic zone radius c)"""
    low, high = A, B    # p(c) = 1 - c^2/b^2 + 2 ln(c/a) increases with c: bisect
    for _ in range(80):
        c = 0.5 * (low + high)
        if 1.0 - c * c / (B * B) + 2.0 * math.log(c / A) < level:
            low = c
        else:
            high = c
    return c * c / (2.0 * rigidity * A * A)


def summary(path, nu, rigidity=100.0):
    """the measures of one run; nan where the run did not get there"""
    data = np.loadtxt(path, comments="#", ndmin=2)
    u, p = data[:, 2], data[:, 3]
    kinetic, potential, plastic = data[:, 6], data[:, 7], data[:, 8]
    radius = A * (1.0 + u)
    work = np.concatenate([[0.0], np.cumsum(0.5 * (p[1:] + p[:-1]) * K_SHEAR * 2.0 * math.pi
                                            * 0.5 * (radius[1:] + radius[:-1]) * np.diff(radius))])
    ref_u, ref_p = reference(nu, rigidity)
    collapse = float(p.max())
    expansion = first_crossing(u, p, PROBE)
    return dict(collapse=collapse, collapse_vs_ln=collapse / (2.0 * math.log(B / A)) - 1.0,
                collapse_vs_reference=collapse / float(ref_p.max()) - 1.0,
                expansion=expansion,
                expansion_vs_hill=expansion / hill_expansion(PROBE, rigidity) - 1.0,
                expansion_vs_reference=expansion / first_crossing(ref_u, ref_p, PROBE) - 1.0,
                elastic=(elastic_slope(u, p, rigidity) / elastic_slope(ref_u, ref_p, rigidity)
                         - 1.0),
                balance=float((kinetic[-1] + potential[-1] + plastic[-1] - work[-1]) / work[-1]),
                reached=float(u[-1]))


def write_table(out, runs):
    lines = ["| run | nu | collapse p / k | vs 2 ln(b/a) | vs reference | u_a/a at 1.3 k "
             "| vs Hill | vs reference | elastic p vs reference | energy balance |",
             "|---|---:|---:|---:|---:|---:|---:|---:|---:|---:|"]
    for label, path, nu, rigidity in runs:
        s = summary(path, nu, rigidity)
        lines.append(f"| {label} | {nu} | {s['collapse']:.4f} | {s['collapse_vs_ln']:+.2%} | "
                     f"{s['collapse_vs_reference']:+.2%} | {s['expansion']:.5f} | "
                     f"{s['expansion_vs_hill']:+.2%} | {s['expansion_vs_reference']:+.2%} | "
                     f"{s['elastic']:+.2%} | {s['balance']:+.1e} |")
    text = "\n".join(lines) + "\n"
    with open(out + ".md", "w") as f:
        f.write(text)
    return text


def plot(out, runs):
    import matplotlib
    matplotlib.use("Agg")
    import matplotlib.pyplot as plt
    fig, ax = plt.subplots(figsize=(7, 4.5))
    hill_u, hill_p = tube_reference.hill()
    ax.plot(hill_u, hill_p, "k:", label="Hill (small strain, incompressible)")
    for nu, style in zip(sorted({nu for _, _, nu, rigidity in runs if rigidity == 100.0}),
                         ("--", "-.", "-", ":")):
        ref_u, ref_p = reference(nu)
        ax.plot(ref_u, ref_p, "k" + style, lw=0.8, label=f"radial reference, nu = {nu}")
    for label, path, nu, rigidity in runs:
        if rigidity != 100.0:
            continue
        data = np.loadtxt(path, comments="#", ndmin=2)
        ax.plot(data[:, 2], data[:, 3], lw=1.2, label=label)
    ax.axhline(2.0 * math.log(B / A), color="grey", lw=0.5)
    ax.set_xlabel("u_a / a")
    ax.set_ylabel("p / k")
    ax.legend(fontsize=7)
    fig.tight_layout()
    fig.savefig(out + ".png", dpi=120)


def main():
    out = sys.argv[1]
    runs = []
    for arg in sys.argv[2:]:
        label, rest = arg.split("=", 1)
        path, nu, *rigidity = rest.split(":")
        runs.append((label, path, float(nu), float(rigidity[0]) if rigidity else 100.0))
    print(write_table(out, runs))
    plot(out, runs)


if __name__ == "__main__":
    main()
