#!/usr/bin/python3
"""Writes a LAMMPS data file of the bending cylinder of Vidal, Bonet & Huerta (2007): radius
0.32 m, length 3.24 m along z, simple cubic lattice of spacing h (default 0.081 m, 1845
particles), volume h^3, density 1000 kg/m^3 (our assumption; the paper gives none).
Types: 1 body, 2 base layer (Z = 0, held fixed), 3 top-centre particle (the tip).
--rotate A B turns the whole body by A degrees about z and then B degrees about x (reference and
current positions alike), for frame-invariance checks. --perturb F moves every particle by a
random offset of up to F h in each direction (seed --seed), for irregular layouts.
--style smd writes LAMMPS's MACHDYN atom style instead of csph (one type; kernel radius h, so
that the MACHDYN support r_i + r_j is 2h like the CSPH default).
--layout nodes (the default) puts the held base layer at z = 0 and the layers up to z = length,
and volumes h^3, so that the discrete body is longer than the cylinder by h and its section
differs from the circle by several % from one spacing to the next. --layout cells makes the
geometry the same at every resolution: particles sit at the centres of cells, the body has
round(length/h) layers between z = 0 and z = length, --clamp-layers held layers lie below z = 0
(type 2), the in-plane lattice of a circle is stretched (by 0 to 5 %) so that the discrete
section's radius of gyration, counting each particle as a square cell, is exactly radius/2,
and the volumes give the section the circle's area. Its type 3 is the top layer and type 4 the
layer below it, from which in.cylinder (-var tip extrapolated) extrapolates the end face.
--section square (cells only) gives a square section of side --side (default sqrt(pi) radius,
the circle's area), which the lattice represents exactly.
Usage: make_cylinder.py [--spacing h] [--rotate A B] [--perturb F] [--style csph|smd]
                        [--layout nodes|cells] [--section circle|square] output.data"""
import argparse
import math
import random


def rotation(z_deg, x_deg):
    """R = Rx(x_deg) Rz(z_deg) as rows"""
    cz, sz = math.cos(math.radians(z_deg)), math.sin(math.radians(z_deg))
    cx, sx = math.cos(math.radians(x_deg)), math.sin(math.radians(x_deg))
    rz = [[cz, -sz, 0.0], [sz, cz, 0.0], [0.0, 0.0, 1.0]]
    rx = [[1.0, 0.0, 0.0], [0.0, cx, -sx], [0.0, sx, cx]]
    return [[sum(rx[a][k] * rz[k][b] for k in range(3)) for b in range(3)] for a in range(3)]


def disc(h, radius):
    """the square-lattice points of spacing h inside the circle"""
    reach = int(math.floor(radius / h + 1e-9))
    return [(i * h, j * h) for j in range(-reach, reach + 1) for i in range(-reach, reach + 1)
            if (i * i + j * j) * h * h <= radius ** 2 * (1 + 1e-9)]


def turned(atoms, rotate):
    turn = rotation(*rotate)
    return [(kind, [sum(turn[a][b] * c for b, c in enumerate(p)) for a in range(3)])
            for kind, p in atoms]


def cylinder(h, radius, length, rotate=(0.0, 0.0)):
    """(type, position) of the lattice particles of the cylinder, nodes layout"""
    layers = int(round(length / h)) + 1
    atoms = []
    for layer in range(layers):
        z = layer * h
        for x, y in disc(h, radius):
            kind = 2 if layer == 0 else (3 if layer == layers - 1 and x == 0.0 and y == 0.0 else 1)
            atoms.append((kind, [x, y, z]))
    return turned(atoms, rotate)


def matched_disc(h, radius):
    """the disc lattice stretched so that its radius of gyration about a diameter, each point
    a square cell of side s h, is radius / 2; returns the points and the stretch s"""
    points = disc(h, radius)
    gyration2 = sum(x * x for x, _ in points) / len(points) + h * h / 12.0
    stretch = 0.5 * radius / math.sqrt(gyration2)
    return [(stretch * x, stretch * y) for x, y in points], stretch


def square(h, side):
    """cell centres of a square section of side side, round(side / h) across"""
    across = max(1, int(round(side / h)))
    pitch = side / across
    return [((i + 0.5) * pitch - 0.5 * side, (j + 0.5) * pitch - 0.5 * side)
            for j in range(across) for i in range(across)]


def cell_body(section, h, length, clamp_layers, rotate=(0.0, 0.0)):
    """(type, position) of a body along z with the given section points, layers at cell
    centres: types 2 (held, z < 0), 1, 4 (the layer below the top) and 3 (the top layer);
    returns the atoms and the layer pitch"""
    layers = max(2, int(round(length / h)))
    pitch = length / layers
    atoms = []
    for layer in range(-clamp_layers, layers):
        kind = 2 if layer < 0 else (3 if layer == layers - 1 else (4 if layer == layers - 2
                                                                   else 1))
        atoms += [(kind, [x, y, (layer + 0.5) * pitch]) for x, y in section]
    return turned(atoms, rotate), pitch


def perturb(atoms, amplitude, seed):
    """moves each particle by a uniform random offset in [-amplitude, amplitude]^3"""
    rng = random.Random(seed)
    return [(kind, [c + rng.uniform(-amplitude, amplitude) for c in p]) for kind, p in atoms]


def write_data(path, atoms, h, density, title, style="csph", span=None, volume=None, box=None):
    """atoms as (type, position), each of volume h^3 (or volume), or as (type, position, volume),
    in atom style csph or smd, in the box [-span, span]^3 or box = ((xlo, xhi), (ylo, yhi),
    (zlo, zhi));
    smd bodies have a single type, as MACHDYN's smd/tlsph takes coefficients for I = J only
    and then finds cross-type pairs unset (inputs select the base and the tip by position)"""
    if span is None:
        span = max(abs(c) for atom in atoms for c in atom[1]) + 3.0
    if style == "smd":
        atoms = [(1, *rest) for _, *rest in atoms]
    ntypes = max(atom[0] for atom in atoms)
    with open(path, "w") as out:
        out.write(f"{title}\n\n{len(atoms)} atoms\n{ntypes} atom types\n\n")
        for axis, (lo, hi) in zip("xyz", box or [(-span, span)] * 3):
            bounds = f"{lo:.15g} {hi:.15g}" if box else f"{lo:.6f} {hi:.6f}"
            out.write(f"{bounds} {axis}lo {axis}hi\n")
        out.write(f"\nAtoms # {style}\n\n")
        for n, (kind, p, *own) in enumerate(atoms, start=1):
            volume_n = own[0] if own else volume or h ** 3
            coords = " ".join(f"{c:.15g}" for c in p)
            if style == "csph":
                out.write(f"{n} {kind} {volume_n:.15g} {density:.15g} {coords} {coords}\n")
            else:    # id type mol vfrac rmass radius contact_radius x0 y0 z0 x y z
                out.write(f"{n} {kind} 1 {volume_n:.15g} {density * volume_n:.15g} {h:.15g} "
                          f"{0.5 * h:.15g} {coords} {coords}\n")


def main():
    parser = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    parser.add_argument("output")
    parser.add_argument("--spacing", type=float, default=0.081)
    parser.add_argument("--radius", type=float, default=0.32)
    parser.add_argument("--length", type=float, default=3.24)
    parser.add_argument("--density", type=float, default=1000.0)
    parser.add_argument("--rotate", type=float, nargs=2, default=(0.0, 0.0),
                        metavar=("Z_DEG", "X_DEG"))
    parser.add_argument("--perturb", type=float, default=0.0)
    parser.add_argument("--seed", type=int, default=1)
    parser.add_argument("--style", choices=("csph", "smd"), default="csph")
    parser.add_argument("--layout", choices=("nodes", "cells"), default="nodes")
    parser.add_argument("--section", choices=("circle", "square"), default="circle")
    parser.add_argument("--side", type=float, default=None)
    parser.add_argument("--clamp-layers", type=int, default=2)
    args = parser.parse_args()

    h, volume, shape = args.spacing, None, "cylinder"
    if args.layout == "nodes":
        if args.section == "square":
            parser.error("--section square needs --layout cells")
        atoms = cylinder(h, args.radius, args.length, args.rotate)
        per_layer = len(disc(h, args.radius))
    else:
        if args.section == "circle":
            section, stretch = matched_disc(h, args.radius)
            area = math.pi * args.radius ** 2
            shape = f"cylinder, section stretched by {stretch:.6f}"
        else:
            side = args.side or math.sqrt(math.pi) * args.radius
            section, area = square(h, side), side * side
            shape = f"square bar of side {side:.6g}"
        atoms, pitch = cell_body(section, h, args.length, args.clamp_layers, args.rotate)
        per_layer, volume = len(section), area / len(section) * pitch
    if args.perturb > 0.0:
        atoms = perturb(atoms, args.perturb * h, args.seed)
    title = (f"CSPH bending {shape}, spacing {h}, {args.layout} layout, rotated "
             f"{args.rotate[0]} deg about z, {args.rotate[1]} deg about x, perturbed "
             f"{args.perturb} h (make_cylinder.py)")
    write_data(args.output, atoms, h, args.density, title, args.style,
               span=math.hypot(args.length, args.radius) + 3.0, volume=volume)
    print(f"{args.output}: {len(atoms)} particles, {per_layer} per layer, "
          f"{len(atoms) // per_layer} layers")


if __name__ == "__main__":
    main()
