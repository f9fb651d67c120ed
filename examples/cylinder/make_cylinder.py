#!/usr/bin/python3
"""Writes a LAMMPS data file (atom style csph) of the bending cylinder of Vidal, Bonet & Huerta
(2007): radius 0.32 m, length 3.24 m along z, simple cubic lattice of spacing h (default 0.081 m,
1845 particles), volume h^3, density 1000 kg/m^3 (our assumption; the paper gives none).
Types: 1 body, 2 base layer (Z = 0, held fixed), 3 top-centre particle (the tip).
--rotate A B turns the whole body by A degrees about z and then B degrees about x (reference and
current positions alike), for frame-invariance checks.
Usage: make_cylinder.py [--spacing h] [--rotate A B] [--radius R] [--length L] output.data"""
import argparse
import math

parser = argparse.ArgumentParser(description=__doc__.split("\n")[0])
parser.add_argument("output")
parser.add_argument("--spacing", type=float, default=0.081)
parser.add_argument("--radius", type=float, default=0.32)
parser.add_argument("--length", type=float, default=3.24)
parser.add_argument("--density", type=float, default=1000.0)
parser.add_argument("--rotate", type=float, nargs=2, default=(0.0, 0.0), metavar=("Z_DEG", "X_DEG"))
args = parser.parse_args()

h = args.spacing
layers = int(round(args.length / h)) + 1
reach = int(math.floor(args.radius / h + 1e-9))
disc = [(i * h, j * h) for j in range(-reach, reach + 1) for i in range(-reach, reach + 1)
        if (i * i + j * j) * h * h <= args.radius ** 2 * (1 + 1e-9)]


def rotation(z_deg, x_deg):
    """R = Rx(x_deg) Rz(z_deg) as rows"""
    cz, sz = math.cos(math.radians(z_deg)), math.sin(math.radians(z_deg))
    cx, sx = math.cos(math.radians(x_deg)), math.sin(math.radians(x_deg))
    rz = [[cz, -sz, 0.0], [sz, cz, 0.0], [0.0, 0.0, 1.0]]
    rx = [[1.0, 0.0, 0.0], [0.0, cx, -sx], [0.0, sx, cx]]
    return [[sum(rx[a][k] * rz[k][b] for k in range(3)) for b in range(3)] for a in range(3)]


R = rotation(*args.rotate)
atoms = []
for layer in range(layers):
    z = layer * h
    for x, y in disc:
        kind = 2 if layer == 0 else (3 if layer == layers - 1 and x == 0.0 and y == 0.0 else 1)
        p = [sum(R[a][b] * c for b, c in enumerate((x, y, z))) for a in range(3)]
        atoms.append((kind, p))

span = math.hypot(args.length, args.radius) + 3.0
with open(args.output, "w") as out:
    out.write(f"CSPH bending cylinder, spacing {h}, rotated {args.rotate[0]} deg about z, "
              f"{args.rotate[1]} deg about x (make_cylinder.py)\n\n")
    out.write(f"{len(atoms)} atoms\n3 atom types\n\n")
    for axis in "xyz":
        out.write(f"{-span:.6f} {span:.6f} {axis}lo {axis}hi\n")
    out.write("\nAtoms # csph\n\n")
    for n, (kind, p) in enumerate(atoms, start=1):
        coords = " ".join(f"{c:.15g}" for c in p)
        out.write(f"{n} {kind} {h ** 3:.15g} {args.density:.15g} {coords} {coords}\n")
print(f"{args.output}: {len(atoms)} particles, {len(disc)} per layer, {layers} layers")
