#!/usr/bin/python3
"""Particles of the flow-round scene: a square block of side W (in units of D) on a square
lattice of spacing dx = D / n (particles at the centres of cells, so that the block is exactly
W D wide at every resolution), with the particles closer to the disc's initial centre than
D/2 + gap removed (the disc's wall surface starts gap - dx/2 away from their centres and grows to
radius D/2 during the set-up), and the outer `layers` layers of type 2 (held); the rest type 1.
Unit thickness (plane strain): each particle has volume dx^2 and mass rho dx^2.
--style smd writes LAMMPS's MACHDYN atom style for bench/in.machdyn_flow_round.

Usage: make_block.py --resolution n [--width W] [--diameter D] [--start x0] [--style csph|smd] OUT
"""
import argparse
import os
import sys

HERE = os.path.dirname(os.path.abspath(__file__))
# one data-file writer for the examples: examples/cylinder/make_cylinder.py
sys.path.insert(0, os.path.join(HERE, "..", "cylinder"))
from make_cylinder import write_data    # noqa: E402


def block(n, width, diameter, start, layers, gap):
    """[(type, (x, y, 0))] in metres"""
    dx = diameter / n
    cells = int(round(width * n))
    atoms = []
    for i in range(cells):
        for j in range(cells):
            x, y = (i + 0.5) * dx - 0.5 * width * diameter, (j + 0.5) * dx - 0.5 * width * diameter
            if (x - start * diameter) ** 2 + y ** 2 < (0.5 * diameter + gap * dx) ** 2:
                continue
            outer = min(i, j, cells - 1 - i, cells - 1 - j) < layers
            atoms.append((2 if outer else 1, (x, y, 0.0)))
    return atoms, dx


def main():
    parser = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    parser.add_argument("--resolution", type=int, default=10, help="D / dx")
    parser.add_argument("--width", type=float, default=10.0, help="block side over D")
    parser.add_argument("--diameter", type=float, default=0.02, help="D in m")
    parser.add_argument("--start", type=float, default=-1.6, help="disc centre x over D")
    parser.add_argument("--layers", type=int, default=2, help="held outer layers")
    parser.add_argument("--gap", type=float, default=0.25, help="over dx, beyond D/2")
    parser.add_argument("--density", type=float, default=1600.0)
    parser.add_argument("--style", choices=("csph", "smd"), default="csph")
    parser.add_argument("out")
    args = parser.parse_args()
    atoms, dx = block(args.resolution, args.width, args.diameter, args.start, args.layers,
                      args.gap)
    span = 0.5 * args.width * args.diameter + 2 * dx
    write_data(args.out, atoms, dx, args.density,
                  f"CSPH flow round a disc: D/dx = {args.resolution}, {args.width} D block",
                  style=args.style, span=span, volume=dx * dx)
    print(f"{len(atoms)} particles, dx = {dx:.6g} m")


if __name__ == "__main__":
    main()
