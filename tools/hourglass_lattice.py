#!/usr/bin/python3
"""Lattice analysis of the hourglass energy of the CSPH pair styles (csph_hourglass.h): on the
line, square, hexagonal, simple cubic and fcc lattices with support R = 2 spacings (cubic
spline), the largest symbol of the hourglass energy over the Brillouin zone (the constants
HOURGLASS_SYMBOL_MAX of pair_csph.cpp and doc/src/fix_csph_dt.rst), the frequency of the
weakest zero-energy mode, and the largest frequency of the linearised operator without and with
hourglass energy, in units of c_P / spacing. A numpy prototype of the analysis; the FFT tool of
the dispersion issue is to supersede it.
Usage: hourglass_lattice.py [--nu 0.4] [--alpha 0.25 ...] [--grid 16]"""
import argparse
import itertools

import numpy as np

SIGMA = {1: 2.0 / 3.0, 2: 10.0 / (7.0 * np.pi), 3: 1.0 / np.pi}
LATTICES = {"line": np.eye(1), "square": np.eye(2),
            "hexagonal": np.array([[1.0, 0.0], [0.5, np.sqrt(3.0) / 2.0]]),
            "simple cubic": np.eye(3),
            "fcc": np.array([[0.0, 1.0, 1.0], [1.0, 0.0, 1.0], [1.0, 1.0, 0.0]]) / np.sqrt(2.0)}


def radial_weight(r, support, d):
    """-W'(r)/r of the normalised cubic spline with support R (h = R/2)"""
    h = 0.5 * support
    q = r / h
    dw = np.where(q < 1.0, -3.0 * q + 2.25 * q * q, np.where(q < 2.0, -0.75 * (2.0 - q) ** 2, 0.0))
    return -SIGMA[d] / h ** (d + 1) * dw / r


def stencil(cell, support=2.0):
    """partner offsets (nearest-neighbour distance 1), scalar weights, moment and gradient
    weights of one particle of a Bravais lattice"""
    d = len(cell)
    offsets = np.array([np.array(n) @ cell for n in itertools.product(range(-4, 5), repeat=d)
                        if 0.0 < np.linalg.norm(np.array(n) @ cell) < support * (1 - 1e-10)])
    volume = abs(np.linalg.det(cell))
    w = volume * radial_weight(np.linalg.norm(offsets, axis=1), support, d)
    moment = (w[:, None, None] * offsets[:, :, None] * offsets[:, None, :]).sum(0)
    gradients = (np.linalg.inv(moment) @ (w[:, None] * offsets).T).T
    return offsets, w, moment, gradients, volume


def symbols(cell, k):
    """complex gradient symbol g(k) and the hourglass symbol n sum w |r|^2 / tr M at k"""
    offsets, w, moment, gradients, _ = stencil(cell)
    phase = np.exp(1j * offsets @ k) - 1.0
    g = (phase[:, None] * gradients).sum(0)
    residual = phase - offsets @ g
    return g, len(cell) * np.sum(w * np.abs(residual) ** 2) / np.trace(moment)


def brillouin_zone(cell, n):
    reciprocal = 2.0 * np.pi * np.linalg.inv(cell).T
    for f in itertools.product(np.arange(n) / n, repeat=len(cell)):
        if any(f):
            yield np.array(f) @ reciprocal


def analyse(name, nu, alphas, grid):
    cell = LATTICES[name]
    d = len(cell)
    if d == 1:    # linear/volumetric: kappa, no shear stiffness; hourglass modulus kappa
        lam, mu, modulus = 1.0, 0.0, 1.0
    else:         # small-strain isotropic elasticity, hourglass modulus mu
        mu = 1.0 / (2.0 * (1.0 + nu))
        lam = nu / ((1.0 + nu) * (1.0 - 2.0 * nu))
        modulus = mu
    p_modulus = lam + 2.0 * mu
    largest_symbol = 0.0
    omega_max = {alpha: 0.0 for alpha in [0.0] + list(alphas)}
    for k in brillouin_zone(cell, grid):
        g, symbol = symbols(cell, k)
        largest_symbol = max(largest_symbol, symbol)
        base = lam * np.outer(g.conj(), g) + mu * np.outer(g, g.conj()) + \
            mu * np.vdot(g, g).real * np.eye(d)
        for alpha in omega_max:
            eigen = np.linalg.eigvalsh(base + alpha * modulus * symbol * np.eye(d)).max()
            omega_max[alpha] = max(omega_max[alpha], np.sqrt(eigen / p_modulus))
    # the weakest zero-energy mode: the zig-zag along the first lattice vector's axis
    k_zigzag = np.pi * np.eye(d)[0] if name in ("line", "square", "simple cubic") else None
    weakest = symbols(cell, k_zigzag)[1] if k_zigzag is not None else float("nan")
    return largest_symbol, weakest, omega_max


def main():
    parser = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    parser.add_argument("--nu", type=float, default=0.4)
    parser.add_argument("--alpha", type=float, nargs="+", default=[0.25, 0.5, 1.0])
    parser.add_argument("--grid", type=int, default=16)
    args = parser.parse_args()
    print(f"| lattice | max hourglass symbol | zig-zag symbol (omega^2 = alpha G/rho x this) "
          f"| omega_max / (c_P/spacing), alpha = 0 | " +
          " | ".join(f"alpha = {a:g}" for a in args.alpha) + " |")
    print("|---|---:|---:|---:|" + "---:|" * len(args.alpha))
    for name in LATTICES:
        grid = args.grid * (4 if len(LATTICES[name]) == 1 else 2 if len(LATTICES[name]) == 2
                            else 1)
        largest, weakest, omega = analyse(name, args.nu, args.alpha, grid)
        print(f"| {name} | {largest:.3f} | {weakest:.3f} | {omega[0.0]:.3f} | " +
              " | ".join(f"{omega[a]:.3f}" for a in args.alpha) + " |")


if __name__ == "__main__":
    main()
