#!/usr/bin/python3
"""Writes data.csph: a periodic 5x5x5 block of CSPH particles with a randomly perturbed
reference configuration (x0), current positions displaced from it, and random velocities,
so that the LAMMPS pair-style harness sees non-zero forces, stresses and a changing state.
With --two-bodies it writes data.csph_contact instead: the same block with the particles of
x > 3 of type 2, two bodies for pair_style csph/contact."""
import random
import sys

two_bodies = "--two-bodies" in sys.argv[1:]
random.seed(20261214)
n, spacing, density = 5, 1.0, 1000.0
lines = []
velocities = []
atom_id = 0
for k in range(n):
    for j in range(n):
        for i in range(n):
            atom_id += 1
            ref = [spacing * (c + 0.5) + random.uniform(-0.1, 0.1) for c in (i, j, k)]
            cur = [c + random.uniform(-0.04, 0.04) for c in ref]
            kind = 2 if two_bodies and i >= 3 else 1
            lines.append(f"{atom_id} {kind} {spacing**3:.1f} {density:.1f} "
                         + " ".join(f"{c:.12f}" for c in cur) + " "
                         + " ".join(f"{c:.12f}" for c in ref))
            velocities.append(f"{atom_id} " + " ".join(f"{random.uniform(-0.5, 0.5):.9f}"
                                                      for _ in range(3)))
with open("data.csph_contact" if two_bodies else "data.csph", "w") as out:
    out.write("CSPH harness test: perturbed periodic block (made by make_data_csph.py)\n\n")
    out.write(f"{atom_id} atoms\n{2 if two_bodies else 1} atom types\n\n")
    for axis in "xyz":
        out.write(f"0.0 {n * spacing:.1f} {axis}lo {axis}hi\n")
    out.write("\nAtoms # csph\n\n" + "\n".join(lines) + "\n")
    out.write("\nVelocities\n\n" + "\n".join(velocities) + "\n")
