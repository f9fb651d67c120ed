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
first moment below 2 dx, where a flat surface gives about 7 dx, away from the held layers)
are counted: at a surface D_m also holds the surface's own traction.
--correct SWEEPS prototypes the cure: each interior row i gets G_ik + w_ik phi_ik xi_i, with
phi_ik = 1 - x_ik . M_i^-1 sum_k w_ik x_ik, which keeps the row's linear consistency for any
vector xi_i, and Jacobi sweeps over the rows choose the xi_i that drive every interior D_m to
zero; it prints the residual after them and how much the gradient weights changed.
Usage: integration_check.py DUMP [--resolution n] [--correct SWEEPS]"""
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


class Stencils:
    """fresh stencils on an arrangement: pairs (owner, partner), offsets, kernel weights and the
    corrected gradient weights G_ik = M_i^-1 w_ik x_ik of every pair"""

    def __init__(self, x, volume, support):
        pairs = cKDTree(x).query_pairs(support, output_type="ndarray")
        self.owner = np.r_[pairs[:, 0], pairs[:, 1]]
        self.partner = np.r_[pairs[:, 1], pairs[:, 0]]
        self.volume = volume
        offset = x[self.partner] - x[self.owner]
        self.weight = volume[self.partner] * cubic_weight(np.linalg.norm(offset, axis=1), support)
        moment = np.zeros((len(x), 2, 2))
        np.add.at(moment, self.owner,
                  self.weight[:, None, None] * offset[:, :, None] * offset[:, None, :])
        inverse = np.linalg.inv(moment)
        self.gradient = np.einsum("nab,nb->na", inverse[self.owner], self.weight[:, None] * offset)
        first_weighted = np.zeros_like(x)
        np.add.at(first_weighted, self.owner, self.weight[:, None] * offset)
        shift = np.einsum("nab,nb->na", inverse, first_weighted)[self.owner]
        # a correction w_ik phi_ik xi_i of row i keeps sum_k x_ik (x) G_ik = I for any xi_i
        self.correction = self.weight * (1.0 - np.einsum("na,na->n", offset, shift))
        first = np.zeros_like(x)
        np.add.at(first, self.owner, offset)
        self.first = np.linalg.norm(first, axis=1)
        self.partners = np.bincount(self.owner, minlength=len(x))

    def residual(self, gradient):
        """D_m = sum_i V_i G_im - V_m sum_k G_mk for every particle (rows of 2)"""
        scattered = self.volume[self.owner][:, None] * gradient
        residual = np.zeros((len(self.volume), 2))
        np.add.at(residual, self.partner, scattered)
        np.add.at(residual, self.owner, -scattered)
        return residual

    def corrected(self, full, sweeps):
        """G + w phi xi after `sweeps` Jacobi sweeps that drive D_m to zero on the rows in
        `full` (D_m depends on xi_m through -V_m sum_k w_mk phi_mk)"""
        diagonal = np.zeros(len(self.volume))
        np.add.at(diagonal, self.owner, self.correction)
        diagonal *= -self.volume
        xi = np.zeros((len(self.volume), 2))
        gradient = self.gradient
        for _ in range(sweeps):
            xi[full] -= self.residual(gradient)[full] / diagonal[full][:, None]
            gradient = self.gradient + self.correction[:, None] * xi[self.owner]
        return gradient


def report(size, strain, full, title):
    print(f"| plastic strain | particles | {title}, median | 90 % |\n|---|---:|---:|---:|")
    for low, high in BINS:
        chosen = full & (strain >= low) & (strain < high)
        if chosen.any():
            print(f"| {low:g} - {high:g} | {chosen.sum()} | {np.median(size[chosen]):.4g} | "
                  f"{np.percentile(size[chosen], 90):.4g} |")


def main():
    parser = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    parser.add_argument("dump")
    parser.add_argument("--resolution", type=int, default=10, help="D / dx")
    parser.add_argument("--correct", type=int, default=0, metavar="SWEEPS",
                        help="also the residual after SWEEPS Jacobi sweeps of the correction")
    args = parser.parse_args()
    atoms = np.loadtxt(args.dump, skiprows=9)
    x, strain, jacobian = atoms[:, 1:3], atoms[:, 5], atoms[:, 6]
    dx = DIAMETER / args.resolution
    rows = Stencils(x, dx * dx * jacobian, 2.0 * dx)
    inside = np.max(np.abs(x), axis=1) < np.max(np.abs(x)) - 4.0 * dx
    full = (rows.partners >= 8) & (rows.first < 2.0 * dx) & inside
    report(np.linalg.norm(rows.residual(rows.gradient), axis=1) / dx, strain, full,
           "abs(f) / (p dx)")
    if args.correct > 0:
        gradient = rows.corrected(full, args.correct)
        print()
        report(np.linalg.norm(rows.residual(gradient), axis=1) / dx, strain, full,
               f"after {args.correct} sweeps")
        change = np.linalg.norm(gradient - rows.gradient, axis=1)
        relative = change / np.linalg.norm(rows.gradient, axis=1)
        for label, chosen in (("interior rows", full[rows.owner]),
                              ("those of plastic strain >= 0.3",
                               full[rows.owner] & (strain[rows.owner] >= 0.3))):
            print(f"correction of the gradient weights over their size, {label}: median "
                  f"{np.median(relative[chosen]):.3g}, "
                  f"90 % {np.percentile(relative[chosen], 90):.3g}, "
                  f"largest {relative[chosen].max():.3g}")


if __name__ == "__main__":
    main()
