#!/usr/bin/python3
"""The integration error of the corrected gradient and its prototyped cure
(examples/flow_round/integration_check.py), on a square lattice and on the same lattice with
its particles moved at random by up to 0.2 of the spacing: a uniform stress leaves no net force
on an interior particle of the lattice (|D_m| below 1e-12 dx), and a clearly nonzero one on the
perturbed lattice (median above 1e-3 dx); 100 Jacobi sweeps of the correction shrink its largest
value inside a thousandfold, and every corrected row still reproduces a linear field exactly
(sum_k x_ik (x) G_ik = I to 1e-10).
Usage: check_integration_correction.py <examples/flow_round>"""
import os
import sys

import numpy as np

sys.path.insert(0, os.path.abspath(sys.argv[1]))
from integration_check import Stencils    # noqa: E402

SPACING, SIDE, SWEEPS = 1.0, 30, 100
failures = []


def interior(rows, x):
    return (rows.partners >= 8) & (np.max(np.abs(x - 0.5 * SIDE), axis=1) < 0.5 * SIDE - 4.0)


def consistency_error(rows, gradient, x, chosen):
    """largest |sum_k x_ik (x) G_ik - I| over the rows in `chosen`"""
    offset = x[rows.partner] - x[rows.owner]
    moment = np.zeros((len(x), 2, 2))
    np.add.at(moment, rows.owner, offset[:, :, None] * gradient[:, None, :])
    return np.abs(moment[chosen] - np.eye(2)).max()


grid = np.stack(np.meshgrid(np.arange(SIDE), np.arange(SIDE)), axis=-1).reshape(-1, 2) * SPACING
rng = np.random.default_rng(1)
for label, x in (("lattice", grid.astype(float)),
                 ("perturbed", grid + rng.uniform(-0.2, 0.2, grid.shape) * SPACING)):
    rows = Stencils(x, np.full(len(x), SPACING ** 2), 2.0 * SPACING)
    inside = interior(rows, x)
    before = np.linalg.norm(rows.residual(rows.gradient), axis=1)[inside]
    gradient = rows.corrected(inside, SWEEPS)
    after = np.linalg.norm(rows.residual(gradient), axis=1)[inside]
    consistency = consistency_error(rows, gradient, x, inside)
    print(f"{label}: |D| median {np.median(before):.3e}, largest {before.max():.3e}; after the "
          f"correction largest {after.max():.3e}; linear consistency {consistency:.2e}")
    if label == "lattice" and not before.max() < 1e-12:
        failures.append(f"lattice: |D| {before.max():.3e} not zero")
    if label == "perturbed" and not np.median(before) > 1e-3:
        failures.append(f"perturbed: |D| median {np.median(before):.3e}, no integration error")
    if not after.max() <= 1e-3 * max(before.max(), 1e-12):
        failures.append(f"{label}: |D| {after.max():.3e} after the correction, from "
                        f"{before.max():.3e}")
    if not consistency < 1e-10:
        failures.append(f"{label}: corrected rows off linear consistency by {consistency:.2e}")

if failures:
    print("FAILED:\n  " + "\n  ".join(failures))
    sys.exit(1)
print("integration correction: uniform stress in equilibrium, linear fields exact")
