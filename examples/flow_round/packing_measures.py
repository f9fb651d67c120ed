#!/usr/bin/python3
"""Two measures of how much denser the particles of a dump of in.flow_round (-var final FILE:
id x y vx vy plastic-strain J) pack than their volumes V0 J say, per bin of plastic strain:
r = ln(V0 J / A) with A the particle's Voronoi area (the area that it occupies: the cells
partition the block), and r = ln(V0 J sum_k W_ik / L) with the kernel sum of the cubic spline
over the particle and its neighbours within the support 2 dx, L that sum on the square lattice
(the measure of a packing penalty). Both are zero for any homogeneous deformation of the
lattice; on a disordered arrangement of the right density the kernel sum also sees how the
neighbours are spread (its pair correlation) and reads denser than the Voronoi area.
Particles whose Voronoi cell is open or reaches into a void (r < -0.4) are left out.
Usage: packing_measures.py DUMP [--resolution n]"""
import argparse

import numpy as np
from scipy.spatial import cKDTree

from analyse_flow import DIAMETER
from integration_check import BINS
from packing import cell_areas


def cubic_kernel(distance, support):
    """the cubic spline W(r) (Monaghan's, h = support / 2), normalised in 2-D"""
    h = 0.5 * support
    s = distance / h
    shape = np.where(s < 1.0, 1.0 - 1.5 * s * s + 0.75 * s ** 3,
                     np.where(s < 2.0, 0.25 * (2.0 - s) ** 3, 0.0))
    return 10.0 / (7.0 * np.pi * h * h) * shape


def lattice_sum(spacing, support):
    """the kernel sum over a square lattice's particle and its neighbours, times spacing^2"""
    reach = int(np.ceil(support / spacing))
    steps = np.arange(-reach, reach + 1) * spacing
    distance = np.hypot(*np.meshgrid(steps, steps)).ravel()
    return spacing * spacing * cubic_kernel(distance, support).sum()


def packing_excess(x, volume, spacing):
    """ln(V / Voronoi area) and ln(V kernel sum / lattice's) of every particle"""
    support = 2.0 * spacing
    pairs = cKDTree(x).query_pairs(support, output_type="ndarray")
    weight = cubic_kernel(np.linalg.norm(x[pairs[:, 0]] - x[pairs[:, 1]], axis=1), support)
    kernel_sum = np.full(len(x), cubic_kernel(0.0, support))
    np.add.at(kernel_sum, pairs[:, 0], weight)
    np.add.at(kernel_sum, pairs[:, 1], weight)
    return (np.log(volume / cell_areas(x[:, 0], x[:, 1])),
            np.log(volume * kernel_sum / lattice_sum(spacing, support)))


def main():
    parser = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    parser.add_argument("dump")
    parser.add_argument("--resolution", type=int, default=10, help="D / dx")
    args = parser.parse_args()
    atoms = np.loadtxt(args.dump, skiprows=9)
    x, strain, jacobian = atoms[:, 1:3], atoms[:, 5], atoms[:, 6]
    dx = DIAMETER / args.resolution
    by_area, by_kernel = packing_excess(x, dx * dx * jacobian, dx)
    closed = np.isfinite(by_area) & (by_area > -0.4)
    print("| plastic strain | particles | r (Voronoi), median | 10 - 90 % | r (kernel sum), median "
          "| 10 - 90 % |\n|---|---:|---:|---:|---:|---:|")
    for low, high in BINS:
        chosen = closed & (strain >= low) & (strain < high)
        if chosen.sum() < 5:
            continue
        cells = [np.percentile(r[chosen], (10, 50, 90)) for r in (by_area, by_kernel)]
        print(f"| {low:g} - {high:g} | {chosen.sum()} | " + " | ".join(
            f"{c[1]:.4f} | {c[0]:.4f} to {c[2]:.4f}" for c in cells) + " |")


if __name__ == "__main__":
    main()
