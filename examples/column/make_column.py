#!/usr/bin/python3
"""Writes a LAMMPS data file (atom style csph) of the twisting column (the SPHinXsys benchmark):
a square column 1 x 1 x 6 m along z on a simple cubic lattice of spacing h (default 1/6 m, so
that a particle sits on the axis), volume h^3, density 1100 kg/m^3.
Types: 1 body, 2 base layer (Z = 0, held fixed), 3 top-centre particle.
Usage: make_column.py [--spacing h] output.data"""
import argparse
import os
import sys

sys.path.insert(0, os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", "cylinder"))
from make_cylinder import write_data    # noqa: E402


def column(h, width, height):
    across = int(round(width / h)) + 1
    layers = int(round(height / h)) + 1
    centre = (across - 1) // 2 if across % 2 else None
    atoms = []
    for k in range(layers):
        for j in range(across):
            for i in range(across):
                kind = 2 if k == 0 else (3 if k == layers - 1 and i == centre and j == centre
                                         else 1)
                atoms.append((kind, [i * h - 0.5 * width, j * h - 0.5 * width, k * h]))
    return atoms


def main():
    parser = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    parser.add_argument("output")
    parser.add_argument("--spacing", type=float, default=1.0 / 6.0)
    parser.add_argument("--width", type=float, default=1.0)
    parser.add_argument("--height", type=float, default=6.0)
    parser.add_argument("--density", type=float, default=1100.0)
    args = parser.parse_args()
    atoms = column(args.spacing, args.width, args.height)
    write_data(args.output, atoms, args.spacing, args.density,
               f"CSPH twisting column, spacing {args.spacing} (make_column.py)",
               span=args.height + 3.0)
    print(f"{args.output}: {len(atoms)} particles")


if __name__ == "__main__":
    main()
