#!/usr/bin/python3
"""An independent finite-element reference for Cook's membrane in plane strain with CSPH's
neo-Hookean law, psi = mu/2 (J^-2/3 tr C - 3) + kappa/2 (J - 1)^2 (tr C counts C_zz = 1): the
trapezoid (0,0), (48,44), (48,60), (0,44) mm, clamped at x = 0, a uniform shear traction on
x = 48 mm whose resultant is `load` per unit thickness (a dead load, in the reference
configuration). Mixed Taylor-Hood triangles (quadratic displacement, continuous linear
pressure p, with kappa/2 (J-1)^2 replaced by p (J - 1) - p^2 / (2 kappa)), which do not lock,
on an n x n grid of the trapezoid split into triangles; six-point quadrature; Newton's method
in load steps, its tangent by complex-step differentiation of P(F). Prints the vertical
displacement of the top corner (48, 60) for each n.

Usage: cook_reference.py [--mu 80.1938] [--kappa 400889.8] [--load 100] [--grids 8 16 32]
(units: mm and N/mm^2, so the displacement is in mm)
"""
import argparse

import numpy as np
import scipy.sparse as sparse
import scipy.sparse.linalg as splinalg

CORNERS = np.array([[0.0, 0.0], [48.0, 44.0], [48.0, 60.0], [0.0, 44.0]])
# six-point rule, exact to degree 4 (Dunavant): barycentric points and weights (area 1/2)
_A, _B = 0.445948490915965, 0.091576213509771
_WA, _WB = 0.223381589678011 / 2.0, 0.109951743655322 / 2.0
QUAD_POINTS = np.array([[_A, _A], [1 - 2 * _A, _A], [_A, 1 - 2 * _A],
                        [_B, _B], [1 - 2 * _B, _B], [_B, 1 - 2 * _B]])
QUAD_WEIGHTS = np.array([_WA, _WA, _WA, _WB, _WB, _WB])


def mesh(n):
    """P2 nodes, triangles (3 vertices then 3 edge midpoints: 01, 12, 20), vertex count"""
    s, t = np.meshgrid(np.linspace(0, 1, n + 1), np.linspace(0, 1, n + 1), indexing="ij")
    s, t = s.ravel(), t.ravel()
    c = CORNERS
    vertices = (np.outer((1 - s) * (1 - t), c[0]) + np.outer(s * (1 - t), c[1]) +
                np.outer(s * t, c[2]) + np.outer((1 - s) * t, c[3]))
    index = np.arange((n + 1) ** 2).reshape(n + 1, n + 1)
    triangles = []
    for i in range(n):
        for j in range(n):
            a, b, cc, d = index[i, j], index[i + 1, j], index[i + 1, j + 1], index[i, j + 1]
            triangles += [(a, b, cc), (a, cc, d)]
    edges = {}
    nodes = list(vertices)
    full = []
    for tri in triangles:
        mids = []
        for p, q in ((tri[0], tri[1]), (tri[1], tri[2]), (tri[2], tri[0])):
            key = (min(p, q), max(p, q))
            if key not in edges:
                edges[key] = len(nodes)
                nodes.append(0.5 * (vertices[p] + vertices[q]))
            mids.append(edges[key])
        full.append(list(tri) + mids)
    return np.array(nodes), np.array(full), len(vertices)


def shape_gradients(L1, L2):
    """P2 shape functions and their derivatives in (L1, L2), L0 = 1 - L1 - L2"""
    L0 = 1.0 - L1 - L2
    N = np.array([L0 * (2 * L0 - 1), L1 * (2 * L1 - 1), L2 * (2 * L2 - 1),
                  4 * L0 * L1, 4 * L1 * L2, 4 * L2 * L0])
    dN1 = np.array([-(4 * L0 - 1), 4 * L1 - 1, 0.0, 4 * (L0 - L1), 4 * L2, -4 * L2])
    dN2 = np.array([-(4 * L0 - 1), 0.0, 4 * L2 - 1, -4 * L1, 4 * L1, 4 * (L0 - L2)])
    return N, np.stack([dN1, dN2], axis=1)


def piola(F, p, mu):
    """in-plane P of the isochoric part plus p J F^-T (F: (..., 2, 2), complex allowed)"""
    J = F[..., 0, 0] * F[..., 1, 1] - F[..., 0, 1] * F[..., 1, 0]
    inv_T = np.stack([np.stack([F[..., 1, 1], -F[..., 1, 0]], -1),
                      np.stack([-F[..., 0, 1], F[..., 0, 0]], -1)], -2) / J[..., None, None]
    trace_C = (F * F).sum(axis=(-1, -2)) + 1.0
    iso = mu * J[..., None, None] ** (-2.0 / 3.0) * (F - trace_C[..., None, None] / 3.0 * inv_T)
    return iso + (p * J)[..., None, None] * inv_T, J, J[..., None, None] * inv_T


class Cook:
    def __init__(self, n, mu, kappa):
        self.nodes, self.tris, self.nvert = mesh(n)
        self.mu, self.kappa = mu, kappa
        X = self.nodes[self.tris[:, :3]]
        jac = np.stack([X[:, 1] - X[:, 0], X[:, 2] - X[:, 0]], axis=2)    # dX/dL
        self.area2 = np.abs(np.linalg.det(jac))
        inv = np.linalg.inv(jac)
        self.grads, self.values = [], []
        for L1, L2 in QUAD_POINTS:
            N, dN = shape_gradients(L1, L2)
            self.grads.append(dN @ inv)    # (elements, 6, 2): dN/dX
            self.values.append(N)
        self.nu_dof = 2 * len(self.nodes)
        self.dofs = np.concatenate([np.stack([2 * self.tris, 2 * self.tris + 1], 2)
                                    .reshape(len(self.tris), 12),
                                    self.nu_dof + self.tris[:, :3]], axis=1)
        self.fixed = np.nonzero(np.abs(self.nodes[:, 0]) < 1e-9)[0]
        self.corner = int(np.argmin(np.linalg.norm(self.nodes - [48.0, 60.0], axis=1)))

    def load_vector(self, load):
        """consistent nodal forces of the traction load/16 along y on x = 48"""
        f = np.zeros(self.nu_dof + self.nvert)
        for tri in self.tris:
            for (p, q), m in zip(((0, 1), (1, 2), (2, 0)), (3, 4, 5)):
                a, b = tri[p], tri[q]
                if abs(self.nodes[a, 0] - 48) < 1e-9 and abs(self.nodes[b, 0] - 48) < 1e-9:
                    length = abs(self.nodes[a, 1] - self.nodes[b, 1])
                    t = load / 16.0 * length
                    for node, share in ((a, 1 / 6), (b, 1 / 6), (tri[m], 4 / 6)):
                        f[2 * node + 1] += t * share
        return f

    def assemble(self, x):
        u = x[:self.nu_dof].reshape(-1, 2)[self.tris]    # (elements, 6, 2)
        pv = x[self.nu_dof:][self.tris[:, :3]]            # (elements, 3)
        residual = np.zeros((len(self.tris), 15))
        tangent = np.zeros((len(self.tris), 15, 15))
        for q, weight in enumerate(QUAD_WEIGHTS):
            G, N = self.grads[q], self.values[q]
            L = np.array([1 - QUAD_POINTS[q].sum(), *QUAD_POINTS[q]])
            F = np.eye(2) + np.einsum("eai,eaj->eij", u, G)
            p = pv @ L
            P, J, dJ = piola(F, p, self.mu)
            w = weight * self.area2
            # B: d F_ij / d u_(a,k) = delta_ik G_aj, dofs ordered (a, k)
            Bu = np.einsum("ik,eaj->eijak", np.eye(2), G).reshape(len(G), 2, 2, 12)
            residual[:, :12] += w[:, None] * np.einsum("eij,eijd->ed", P, Bu)
            residual[:, 12:] += w[:, None] * ((J - 1.0) - p / self.kappa)[:, None] * L
            A = np.zeros((len(G), 2, 2, 2, 2))
            for k in range(2):
                for m in range(2):
                    step = np.zeros((2, 2))
                    step[k, m] = 1e-30
                    A[:, :, :, k, m] = piola(F + 1j * step, p, self.mu)[0].imag / 1e-30
            Kuu = np.einsum("eijd,eijkm,ekmc->edc", Bu, A, Bu)
            Kup = np.einsum("eijd,eij,l->edl", Bu, dJ, L)
            tangent[:, :12, :12] += w[:, None, None] * Kuu
            tangent[:, :12, 12:] += w[:, None, None] * Kup
            tangent[:, 12:, :12] += w[:, None, None] * Kup.transpose(0, 2, 1)
            tangent[:, 12:, 12:] -= w[:, None, None] * np.outer(L, L) / self.kappa
        size = self.nu_dof + self.nvert
        R = np.zeros(size)
        np.add.at(R, self.dofs, residual)
        rows = np.repeat(self.dofs, 15, axis=1).ravel()
        cols = np.tile(self.dofs, (1, 15)).ravel()
        K = sparse.csr_matrix((tangent.ravel(), (rows, cols)), shape=(size, size))
        return R, K

    def solve(self, load, steps=10):
        x = np.zeros(self.nu_dof + self.nvert)
        free = np.ones(len(x), bool)
        free[2 * self.fixed] = free[2 * self.fixed + 1] = False
        f_total = self.load_vector(load)
        for step in range(1, steps + 1):
            f = f_total * step / steps
            for _ in range(30):
                R, K = self.assemble(x)
                R -= f
                dx = splinalg.spsolve(K[free][:, free].tocsc(), -R[free])
                x[free] += dx
                if np.max(np.abs(dx[:self.nu_dof])) < 1e-11:
                    break
            else:
                raise RuntimeError(f"Newton did not converge at load step {step}")
        return x[2 * self.corner + 1]


def main():
    parser = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    parser.add_argument("--mu", type=float, default=80.1938)
    parser.add_argument("--kappa", type=float, default=400889.8)
    parser.add_argument("--load", type=float, default=100.0)
    parser.add_argument("--grids", type=int, nargs="+", default=[8, 16, 32])
    args = parser.parse_args()
    for n in args.grids:
        tip = Cook(n, args.mu, args.kappa).solve(args.load)
        print(f"n = {n:3d}: vertical displacement of the top corner {tip:.6f}")


if __name__ == "__main__":
    main()
