#!/usr/bin/python3
"""Reference solutions of the displacement-controlled thick-walled tube (plane strain, inner
radius a, outer b, free outer surface, J2 without hardening, shear strength k, shear modulus G).

hill(...): Hill's (1950) small-strain solution for an incompressible solid: the plastic zone
a <= r <= c carries p = k (1 - c^2/b^2 + 2 ln(c/a)) and u_a / a = k c^2 / (2 G a^2); the
collapse pressure is 2 k ln(b/a).

radial(...): the same problem in the material of CSPH's j2 model (Hencky elasticity, J2
plasticity by the exponential return in logarithmic strains, any Poisson's ratio, finite
strain), solved quasi-statically to round-off on a fine 1-D radial mesh: the principal axes are
r, theta, z throughout, so the logarithmic strains are (ln dr/dR, ln r/R, 0) and the return is
the small-strain one in those strains. Linear elements, one point at the middle of each (which
keeps the area of an incompressible element exactly), Newton's method per load step; p is the
Cauchy pressure on the current inner surface.

Usage: tube_reference.py [--nu 0.49] [--umax 0.03] [--elements 400] [--steps 600] OUT.csv
"""
import argparse
import math

import numpy as np


def hill(a=0.01, b=0.02, k=1.0e4, G=1.0e6, points=200):
    """(u_a / a, p / k) of Hill's incompressible solution, elastic range and plastic zone"""
    elastic_limit = k * (1.0 - a * a / (b * b))
    ua = []
    p = []
    for pressure in np.linspace(0.0, elastic_limit, points // 4, endpoint=False):
        ua.append(pressure / (2.0 * G * (1.0 / a ** 2 - 1.0 / b ** 2)) / a ** 2)
        p.append(pressure / k)
    for c in np.linspace(a, b, points):
        ua.append(k * c * c / (2.0 * G * a * a))
        p.append(1.0 - c * c / (b * b) + 2.0 * math.log(c / a))
    return np.array(ua), np.array(p)


class Radial:
    """the 1-D finite-strain problem on `elements` elements, graded toward the inner surface"""

    def __init__(self, a, b, k, G, nu, elements):
        self.K = 2.0 * G * (1.0 + nu) / (3.0 * (1.0 - 2.0 * nu))
        self.G, self.radius = G, math.sqrt(2.0 / 3.0) * math.sqrt(3.0) * k
        s = np.linspace(0.0, 1.0, elements + 1)
        self.R = a * (b / a) ** s    # equal ratios: finer where the strains are larger
        self.Rm = 0.5 * (self.R[1:] + self.R[:-1])
        self.dR = np.diff(self.R)
        self.area = 0.5 * (self.R[1:] ** 2 - self.R[:-1] ** 2)    # per radian
        self.plastic = np.zeros((elements, 3))    # plastic log strains (r, theta, z)
        self.r = self.R.copy()

    def stress(self, r, plastic):
        """Kirchhoff stresses (r, theta, z) per element, and the plastic strains after the return"""
        strain = np.stack([np.log(np.diff(r) / self.dR),
                           np.log(0.5 * (r[1:] + r[:-1]) / self.Rm),
                           np.zeros(len(self.dR))], axis=1) - plastic
        volumetric = strain.sum(axis=1)
        deviator = strain - volumetric[:, None] / 3.0
        norm = 2.0 * self.G * np.linalg.norm(deviator, axis=1)
        factor = np.where(norm > self.radius, self.radius / np.maximum(norm, 1e-300), 1.0)
        new_plastic = plastic + deviator * (1.0 - factor)[:, None]
        tau = self.K * volumetric[:, None] + 2.0 * self.G * deviator * factor[:, None]
        return tau, new_plastic

    def residual(self, r):
        """d(energy)/d r at every node, per radian, with the plastic state of the last step"""
        tau, _ = self.stress(r, self.plastic)
        dlr = 1.0 / np.diff(r)
        dlt = 0.5 / (0.5 * (r[1:] + r[:-1]))
        force = np.zeros(len(r))
        force[1:] += self.area * (tau[:, 0] * dlr + tau[:, 1] * dlt)
        force[:-1] += self.area * (-tau[:, 0] * dlr + tau[:, 1] * dlt)
        return force

    def jacobian(self, r, step):
        """tridiagonal d residual / d r by differences, three colours of nodes"""
        n = len(r)
        J = np.zeros((n, n))
        base = self.residual(r)
        for colour in range(3):
            trial = r.copy()
            trial[colour::3] += step
            change = (self.residual(trial) - base) / step
            for node in range(colour, n, 3):
                for row in (node - 1, node, node + 1):
                    if 0 <= row < n:
                        J[row, node] = change[row]
        return J

    def solve(self, inner):
        """equilibrium with the inner radius given; returns p (Cauchy, on the current surface)"""
        r = self.r * (inner / self.r[0])
        r[0] = inner
        for _ in range(50):
            J = self.jacobian(r, 1e-9 * self.R[0])
            update = np.linalg.solve(J[1:, 1:], self.residual(r)[1:])
            r[1:] -= update
            # the residual's round-off floor is far above zero (terms of size K cancel): stop
            # on the update instead
            if np.max(np.abs(update)) < 1e-14 * self.R[0]:
                break
        else:
            raise RuntimeError("Newton did not converge")
        force = self.residual(r)
        self.r = r
        _, self.plastic = self.stress(r, self.plastic)
        return force[0] / r[0]

    def plastic_radius(self):
        yielded = np.abs(self.plastic).sum(axis=1) > 1e-12
        return self.r[1:][yielded].max() if yielded.any() else self.r[0]


def radial(nu, umax=0.03, a=0.01, b=0.02, k=1.0e4, G=1.0e6, elements=400, steps=600):
    """(u_a / a, p / k, c / a) of the finite-strain solution in steps of the inner radius"""
    tube = Radial(a, b, k, G, nu, elements)
    rows = [(0.0, 0.0, 1.0)]
    for u in np.linspace(0.0, umax, steps + 1)[1:]:
        p = tube.solve(a * (1.0 + u))
        rows.append((u, p / k, tube.plastic_radius() / a))
    return np.array(rows)


def main():
    parser = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    parser.add_argument("--nu", type=float, default=0.49)
    parser.add_argument("--umax", type=float, default=0.03)
    parser.add_argument("--elements", type=int, default=400)
    parser.add_argument("--steps", type=int, default=600)
    parser.add_argument("out")
    args = parser.parse_args()
    rows = radial(args.nu, args.umax, elements=args.elements, steps=args.steps)
    np.savetxt(args.out, rows, delimiter=",", header="ua_over_a,p_over_k,c_over_a",
               comments="")
    print(f"nu = {args.nu}: largest p / k {rows[:, 1].max():.5f} at u_a / a "
          f"{rows[rows[:, 1].argmax(), 0]:.5f}")


if __name__ == "__main__":
    main()
