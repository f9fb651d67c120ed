#!/usr/bin/python3
"""Converts each frame of a LAMMPS text dump (dump custom with x y z columns) into a legacy VTK
polydata file that ParaView opens directly; every other column becomes a point field.
OVITO reads the LAMMPS dump itself.  Usage: dump2vtk.py file.dump [output prefix]"""
import sys


def frames(path):
    with open(path) as dump:
        lines = iter(dump.read().splitlines())
    for line in lines:
        if line.startswith("ITEM: TIMESTEP"):
            step = int(next(lines))
        elif line.startswith("ITEM: NUMBER OF ATOMS"):
            count = int(next(lines))
        elif line.startswith("ITEM: ATOMS"):
            columns = line.split()[2:]
            rows = [next(lines).split() for _ in range(count)]
            yield step, columns, rows


def write_vtk(path, step, columns, rows):
    xyz = [columns.index(c) for c in ("x", "y", "z")]
    with open(path, "w") as out:
        out.write(f"# vtk DataFile Version 3.0\nLAMMPS dump step {step}\nASCII\nDATASET POLYDATA\n")
        out.write(f"POINTS {len(rows)} double\n")
        out.writelines(" ".join(row[i] for i in xyz) + "\n" for row in rows)
        out.write(f"VERTICES {len(rows)} {2 * len(rows)}\n")
        out.writelines(f"1 {n}\n" for n in range(len(rows)))
        out.write(f"POINT_DATA {len(rows)}\n")
        for i, name in enumerate(columns):
            if i in xyz:
                continue
            out.write(f"SCALARS {name.replace('[', '_').replace(']', '')} double 1\n"
                      "LOOKUP_TABLE default\n")
            out.writelines(row[i] + "\n" for row in rows)


source = sys.argv[1]
prefix = sys.argv[2] if len(sys.argv) > 2 else source.rsplit(".", 1)[0]
written = 0
for step, columns, rows in frames(source):
    write_vtk(f"{prefix}.{step:08d}.vtk", step, columns, rows)
    written += 1
print(f"wrote {written} VTK files {prefix}.<step>.vtk")
