#!/usr/bin/python3
"""The two packing measures of examples/flow_round/packing_measures.py on a square lattice, on
the same lattice compressed homogeneously (its volumes with it) and on the lattice with its
particles moved at random by up to 0.2 of the spacing (its volumes unchanged, so its density
is right): both measures are zero to round-off on the lattice and its compression; on the
disordered arrangement the mean Voronoi area of the interior stays within 1 % of the particles'
volume (the cells partition the area) while the mean kernel sum reads denser by more than
1.5 %, the bias that makes a packing penalty store energy in a flow.
Usage: check_packing_measures.py <examples/flow_round>"""
import os
import sys

import numpy as np

sys.path.insert(0, os.path.abspath(sys.argv[1]))
from packing_measures import packing_excess    # noqa: E402

SIDE = 30
failures = []
grid = np.stack(np.meshgrid(np.arange(SIDE), np.arange(SIDE)), axis=-1).reshape(-1, 2)
inside = np.max(np.abs(grid - 0.5 * SIDE), axis=1) < 0.5 * SIDE - 4.0
rng = np.random.default_rng(1)
cases = (("lattice", grid.astype(float), 1.0),
         ("compressed", 0.99 * grid, 0.99),
         ("disordered", grid + rng.uniform(-0.2, 0.2, grid.shape), 1.0))
for label, x, spacing in cases:
    by_area, by_kernel = (r[inside] for r in packing_excess(x, np.full(len(x), spacing ** 2),
                                                             spacing))
    print(f"{label}: Voronoi median {np.median(by_area):.4f}, largest "
          f"{np.abs(by_area).max():.2e}; kernel sum median {np.median(by_kernel):.4f}, "
          f"largest {np.abs(by_kernel).max():.2e}")
    if label != "disordered":
        if not max(np.abs(by_area).max(), np.abs(by_kernel).max()) < 1e-9:
            failures.append(f"{label}: a homogeneous deformation reads as a packing")
    else:
        area_excess = np.mean(np.exp(-by_area)) - 1.0
        kernel_excess = np.mean(np.exp(by_kernel)) - 1.0
        print(f"disordered: mean area / volume - 1 {area_excess:.4f}, mean kernel sum over the "
              f"lattice's - 1 {kernel_excess:.4f}")
        if not abs(area_excess) < 0.01:
            failures.append(f"disordered: mean Voronoi area off the volume by {area_excess:.4f}")
        if not kernel_excess > 0.015:
            failures.append(f"disordered: mean kernel sum excess {kernel_excess:.4f}, no bias")

if failures:
    print("FAILED:\n  " + "\n  ".join(failures))
    sys.exit(1)
print("packing measures: zero for homogeneous deformations; the kernel sum biased by disorder")
