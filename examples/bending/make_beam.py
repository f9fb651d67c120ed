#!/usr/bin/python3
"""Particles of the plane-strain beam of examples/bending: the rectangle 0 <= x <= L,
-H/2 <= y <= H/2 on a square lattice of spacing h = H / n with particles on every edge (nodes
layout), each of its share of the area (half on an edge, a quarter at a corner), so that the
volumes add up to L H. Types: 1 the body, 2 the left end x = 0, 3 the right end x = L.

Usage: make_beam.py --across n [--height H] [--length L] [--density rho] OUT
"""
import argparse
import os
import sys

HERE = os.path.dirname(os.path.abspath(__file__))
# one data-file writer for the examples: examples/cylinder/make_cylinder.py
sys.path.insert(0, os.path.join(HERE, "..", "cylinder"))
from make_cylinder import write_data    # noqa: E402


def beam(n, height, length):
    h = height / n
    columns = round(length / h)
    atoms = []
    for i in range(columns + 1):
        for j in range(n + 1):
            share = (0.5 if i in (0, columns) else 1.0) * (0.5 if j in (0, n) else 1.0)
            kind = 2 if i == 0 else 3 if i == columns else 1
            atoms.append((kind, (i * h, j * h - 0.5 * height, 0.0), share * h * h))
    return atoms, h


def main():
    parser = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    parser.add_argument("--across", type=int, default=20, help="intervals over the height")
    parser.add_argument("--height", type=float, default=0.01)
    parser.add_argument("--length", type=float, default=0.04)
    parser.add_argument("--density", type=float, default=1600.0)
    parser.add_argument("out")
    args = parser.parse_args()
    atoms, h = beam(args.across, args.height, args.length)
    write_data(args.out, atoms, h, args.density,
                  f"CSPH plane-strain beam {args.length} x {args.height} m, h = {h:.6g} m",
                  span=2.0 * args.length)
    print(f"{len(atoms)} particles, h = {h:.6g} m")


if __name__ == "__main__":
    main()
