#!/usr/bin/python3
"""How densely the particles pack round the disc, against how they started: the Voronoi area
of each particle in the first and the last frame of a dump of in.flow_round (-var dump_every:
the columns id and x y are found by name), for the particles whose cell is closed and small in
both (not those at the wake or the disc, whose cells reach into the void), per ring of distance
from the disc's centre: the mean ratio of the areas and the area lost, in D^2. The particles'
J does not follow this packing: where the ratio is below 1 with J near 1, the area lost is
what the wake gains.
Usage: packing.py DUMP TRAVEL    (TRAVEL: the disc's travel over D at the last frame)"""
import sys

import numpy as np
from scipy.spatial import Voronoi

from analyse_flow import DIAMETER
from volume_check import START

RINGS = ((0.5, 1.0), (1.0, 2.0), (2.0, 3.0), (3.0, 9.0))    # distance from the centre over D


def frame_positions(frame):
    """x, y of one dump frame's atoms, sorted by id"""
    header, atoms = frame.split("ITEM: ATOMS")[1].split("\n", 1)
    columns = header.split()
    table = np.loadtxt(atoms.strip().splitlines(), ndmin=2)
    table = table[np.argsort(table[:, columns.index("id")])]
    return table[:, columns.index("x")], table[:, columns.index("y")]


def cell_areas(x, y):
    """the area of each point's Voronoi cell, nan where the cell is open"""
    diagram = Voronoi(np.c_[x, y])
    areas = np.full(len(x), np.nan)
    for point, region in enumerate(diagram.point_region):
        corners = diagram.regions[region]
        if corners and -1 not in corners:
            cx, cy = diagram.vertices[corners].T
            areas[point] = 0.5 * abs(np.dot(cx, np.roll(cy, 1)) - np.dot(cy, np.roll(cx, 1)))
    return areas


def main():
    path, travel = sys.argv[1], float(sys.argv[2])
    frames = open(path).read().split("ITEM: TIMESTEP")[1:]
    (x0, y0), (x, y) = frame_positions(frames[0]), frame_positions(frames[-1])
    first, last = cell_areas(x0, y0), cell_areas(x, y)
    typical = np.nanmedian(first)
    closed = (first < 1.5 * typical) & (last < 1.5 * typical)    # nan compares false
    distance = np.hypot(x - (START + travel) * DIAMETER, y) / DIAMETER
    print(f"{closed.sum()} of {len(x)} particles with closed cells in both frames; area lost "
          f"{(first - last)[closed].sum() / DIAMETER ** 2:.3f} D^2")
    for near, far in RINGS:
        ring = closed & (distance >= near) & (distance < far)
        print(f"{near:.1f} to {far:.1f} D from the centre: {ring.sum()} particles, mean area "
              f"ratio {np.mean(last[ring] / first[ring]):.4f}, area lost "
              f"{(first - last)[ring].sum() / DIAMETER ** 2:.3f} D^2")


if __name__ == "__main__":
    main()
