#!/usr/bin/python3
"""Particles of the thick-walled tube: an annulus a <= r <= b in a polar layout of `across`
rings of width dx = (b - a) / across, ring k at radius a + (k - 1/2) dx with round(2 pi r / dx)
particles at the angles (j + 1/2) 2 pi / n (none on an axis), each of the ring's area over its
count, so that the particles' volumes add up to the annulus exactly at every resolution.
Plane strain, unit thickness; one type. --style smd writes LAMMPS's MACHDYN atom style.

Usage: make_tube.py --across n [--inner a] [--outer b] [--density rho] [--style csph|smd] OUT
"""
import argparse
import math
import os
import sys

HERE = os.path.dirname(os.path.abspath(__file__))
# one data-file writer for the examples: examples/cylinder/make_cylinder.py
sys.path.insert(0, os.path.join(HERE, "..", "cylinder"))
from make_cylinder import write_data    # noqa: E402


def annulus(inner, outer, across, layout="cells"):
    """[(type, (x, y, 0), volume)] and the ring width"""
    width = (outer - inner) / across
    atoms = []
    rings = across if layout == "cells" else across + 1
    for ring in range(rings):
        offset = 0.5 if layout == "cells" else 0.0
        radius = inner + (ring + offset) * width
        low, high = max(inner, radius - 0.5 * width), min(outer, radius + 0.5 * width)
        count = max(3, round(2.0 * math.pi * radius / width))
        volume = math.pi * (high * high - low * low) / count
        for j in range(count):
            angle = (j + 0.5) * 2.0 * math.pi / count
            atoms.append((1, (radius * math.cos(angle), radius * math.sin(angle), 0.0), volume))
    return atoms, width


def main():
    parser = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    parser.add_argument("--across", type=int, default=20, help="rings across the wall")
    parser.add_argument("--inner", type=float, default=0.01, help="a in m")
    parser.add_argument("--outer", type=float, default=0.02, help="b in m")
    parser.add_argument("--density", type=float, default=1600.0)
    parser.add_argument("--layout", choices=("cells", "nodes"), default="cells")
    parser.add_argument("--style", choices=("csph", "smd"), default="csph")
    parser.add_argument("out")
    args = parser.parse_args()
    atoms, width = annulus(args.inner, args.outer, args.across, args.layout)
    write_data(args.out, atoms, width, args.density,
                  f"CSPH thick-walled tube: a = {args.inner}, b = {args.outer}, "
                  f"{args.across} rings across", style=args.style,
                  span=args.outer * 1.5 + 2 * width)
    print(f"{len(atoms)} particles, ring width {width:.6g} m")


if __name__ == "__main__":
    main()
