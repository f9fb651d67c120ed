#!/usr/bin/python3
"""Particles of Cook's membrane: the trapezoid (0,0), (48,44), (48,60), (0,44) mm (written in
metres), in columns x = i h, h = 48 mm / n, i = 0..n, each column's particles evenly spaced from
the bottom edge to the top edge (on both edges) at a spacing as close to h as an integer count
allows. Each particle's volume is its share of the area by the trapezoidal rule in both
directions (half at the ends of its column, half columns at x = 0 and x = 48 mm), which adds up
to the trapezoid's area exactly, as the height is linear in x. Types: 1 the body, 2 the clamped
edge x = 0, 3 the loaded edge x = 48 mm. Plane strain, unit thickness.

Usage: make_cook.py --across n [--density rho] OUT
"""
import argparse
import os
import sys

HERE = os.path.dirname(os.path.abspath(__file__))
# one data-file writer for the examples: examples/cylinder/make_cylinder.py
sys.path.insert(0, os.path.join(HERE, "..", "cylinder"))
from make_cylinder import write_data    # noqa: E402
MM = 1.0e-3


def membrane(n):
    """[(type, (x, y, 0), volume)] in metres, and the column spacing h"""
    h = 48.0 / n
    atoms = []
    for i in range(n + 1):
        x = i * h
        bottom, top = 44.0 * x / 48.0, 44.0 + 16.0 * x / 48.0
        intervals = max(1, round((top - bottom) / h))
        step = (top - bottom) / intervals
        width = h * (0.5 if i in (0, n) else 1.0)
        kind = 2 if i == 0 else 3 if i == n else 1
        for j in range(intervals + 1):
            length = step * (0.5 if j in (0, intervals) else 1.0)
            atoms.append((kind, (x * MM, (bottom + j * step) * MM, 0.0), width * length * MM * MM))
    return atoms, h * MM


def main():
    parser = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    parser.add_argument("--across", type=int, default=16, help="column intervals over 48 mm")
    parser.add_argument("--density", type=float, default=1000.0)
    parser.add_argument("out")
    args = parser.parse_args()
    atoms, h = membrane(args.across)
    write_data(args.out, atoms, h, args.density,
                  f"CSPH Cook's membrane: {args.across} columns of {h * 1e3:.4g} mm",
                  span=0.15)
    area = sum(v for _, _, v in atoms)
    print(f"{len(atoms)} particles, h = {h:.6g} m, area {area / MM ** 2:.6f} mm^2 (1440)")


if __name__ == "__main__":
    main()
