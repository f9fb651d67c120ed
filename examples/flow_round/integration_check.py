#!/usr/bin/python3
"""The net force that a uniform stress leaves on the particles of a dump of in.flow_round (-var
final FILE: id x y vx vy plastic-strain J), per bin of plastic strain: the integration error of
the corrected gradient on that arrangement. In the variational force of the corrected gradient,
particle m feels f_m = -sum_i V_i P_i g_i(m), with g_i(m) = dF_i/dx_m = G_im (m a partner of i)
and -sum_k G_mk (m = i); under a uniform stress P = -p I this is p D_m with
    D_m = sum_i V_i G_im - V_m sum_k G_mk,
which a continuum leaves at zero inside the body (the divergence of a constant). A square lattice
gives D_m = 0 by symmetry (csph/tlsph keeps its stencils there); a disordered arrangement does
not, and the confinement p then pushes every particle with |D_m| p, whatever its stress.
The stencils here are fresh ones on the dump's positions (all particles within the support
2 dx, kernel weights w = V (-W'(r) / r) of the cubic spline, G_ik = M_i^-1 w_ik x_ik): the
updated Lagrangian's rows carry rest offsets and weights of their own, so this measures the
arrangement, not the rows exactly. Only particles whose stencil is full (at least 8 partners,
first moment below 2 dx, where a flat surface gives about 7 dx, away from the held layers) are counted: at a surface D_m also holds
the surface's own traction.
Usage: integration_check.py DUMP [--resolution n]"""
import argparse

import numpy as np
from scipy.spatial import cKDTree

from analyse_flow import DIAMETER

BINS = ((0.0, 0.01), (0.01, 0.3), (0.3, 1.0), (1.0, 3.0), (3.0, np.inf))    # plastic strain


def cubic_weight(distance, support):
    """-W'(r) / r of the cubic spline (Monaghan's, h = support / 2), up to a constant factor"""
    s = 2.0 * distance / support
    slope = np.where(s < 1.0, -3.0 * s + 2.25 * s * s, -0.75 * (2.0 - s) ** 2)
    return -slope / np.maximum(distance, 1.0e-300)


def uniform_stress_residual(x, volume, support):
    """D_m for every particle (rows of 2), the partners' count and the first moment's length"""
    pairs = cKDTree(x).query_pairs(support, output_type="ndarray")
    owner = np.r_[pairs[:, 0], pairs[:, 1]]
    partner = np.r_[pairs[:, 1], pairs[:, 0]]
    offset = x[partner] - x[owner]
    weight = volume[partner] * cubic_weight(np.linalg.norm(offset, axis=1), support)
    moment = np.zeros((len(x), 2, 2))
    np.add.at(moment, owner, weight[:, None, None] * offset[:, :, None] * offset[:, None, :])
    gradient = np.einsum("nab,nb->na", np.linalg.inv(moment)[owner], weight[:, None] * offset)
    residual = np.zeros_like(x)
    np.add.at(residual, partner, volume[owner][:, None] * gradient)
    np.add.at(residual, owner, -volume[owner][:, None] * gradient)
    first = np.zeros_like(x)
    np.add.at(first, owner, offset)
    return residual, np.bincount(owner, minlength=len(x)), np.linalg.norm(first, axis=1)


def main():
    parser = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    parser.add_argument("dump")
    parser.add_argument("--resolution", type=int, default=10, help="D / dx")
    args = parser.parse_args()
    atoms = np.loadtxt(args.dump, skiprows=9)
    x, strain, jacobian = atoms[:, 1:3], atoms[:, 5], atoms[:, 6]
    dx = DIAMETER / args.resolution
    residual, partners, first = uniform_stress_residual(x, dx * dx * jacobian, 2.0 * dx)
    size = np.linalg.norm(residual, axis=1) / dx    # |f_m| / (p dx)
    inside = np.max(np.abs(x), axis=1) < np.max(np.abs(x)) - 4.0 * dx
    full = (partners >= 8) & (first < 2.0 * dx) & inside
    print("| plastic strain | particles | abs(f) / (p dx), median | 90 % |\n|---|---:|---:|---:|")
    for low, high in BINS:
        chosen = full & (strain >= low) & (strain < high)
        if chosen.any():
            print(f"| {low:g} - {high:g} | {chosen.sum()} | {np.median(size[chosen]):.4f} | "
                  f"{np.percentile(size[chosen], 90):.4f} |")


if __name__ == "__main__":
    main()
