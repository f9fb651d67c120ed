#!/usr/bin/python3
"""Particles of the simple-shear scene: a plane-strain layer of `rows` rows of `columns`
particles on a square lattice of spacing dx (particles at the centres of cells), periodic
along x, between two walls of `layers` rows each: type 1 the layer, type 2 the bottom wall,
type 3 the top wall. Unit thickness: each particle has volume dx^2 and mass rho dx^2.

Usage: make_layer.py [--columns 20] [--rows 20] [--layers 2] [--spacing 0.002] OUT
"""
import argparse
import os
import sys

HERE = os.path.dirname(os.path.abspath(__file__))
# one data-file writer for the examples: examples/cylinder/make_cylinder.py
sys.path.insert(0, os.path.join(HERE, "..", "cylinder"))
from make_cylinder import write_data    # noqa: E402


def layer(columns, rows, layers, dx):
    """[(type, (x, y, 0))] in metres, y = 0 at the bottom wall's outer edge"""
    atoms = []
    for i in range(columns):
        for j in range(rows + 2 * layers):
            kind = 2 if j < layers else (3 if j >= rows + layers else 1)
            atoms.append((kind, ((i + 0.5) * dx, (j + 0.5) * dx, 0.0)))
    return atoms


def main():
    parser = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    parser.add_argument("--columns", type=int, default=20, help="particles along x (periodic)")
    parser.add_argument("--rows", type=int, default=20, help="rows of the sheared layer")
    parser.add_argument("--layers", type=int, default=2, help="rows of each wall")
    parser.add_argument("--spacing", type=float, default=0.002, help="dx in m")
    parser.add_argument("--density", type=float, default=1600.0)
    parser.add_argument("out")
    args = parser.parse_args()
    dx = args.spacing
    atoms = layer(args.columns, args.rows, args.layers, dx)
    height = (args.rows + 2 * args.layers) * dx
    # periodic along x: the box is exactly the period there
    box = ((0.0, args.columns * dx), (-2.0 * dx, height + 2.0 * dx), (-dx, dx))
    write_data(args.out, atoms, dx, args.density,
               f"CSPH simple shear: {args.columns} x {args.rows} layer, spacing {dx:g} m",
               volume=dx * dx, box=box)
    print(f"{len(atoms)} particles, dx = {dx:.6g} m")


if __name__ == "__main__":
    main()
