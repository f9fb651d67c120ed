#!/usr/bin/python3
"""The particles' volumes against the area they occupy, from a final dump of in.flow_round
(-var final FILE: id x y vx vy plastic-strain J): the sum of V0 J over the particles, the held
block's area less the disc, and the area of the voids (points of a grid farther than 0.75 dx
from every particle, outside the disc). In a particle system whose J follows its positions the
first equals the second less the third.
Usage: volume_check.py DUMP TRAVEL [--resolution n] [--confine p0/k]    (TRAVEL: the disc's
travel over D when the dump was written, as the .dat file gives it)"""
import argparse
import math

import numpy as np
from scipy.spatial import cKDTree

from analyse_flow import DIAMETER, K_SHEAR as SHEAR    # this folder: the scene's k and D

RIGIDITY, NU, START, WIDTH = 100.0, 0.49, -1.6, 10.0    # in.flow_round's defaults


def held_half_side(confine):
    """half the side of the held block after the confinement (flow_round.shared)"""
    shear = RIGIDITY * SHEAR
    bulk = 2.0 * shear * (1.0 + NU) / (3.0 * (1.0 - 2.0 * NU))
    return 0.5 * WIDTH * DIAMETER * math.exp(-confine * SHEAR / (2.0 * bulk + 2.0 * shear / 3.0))


def areas(path, travel, resolution, confine, samples=801):
    atoms = np.loadtxt(path, skiprows=9)
    x, y, jacobian = atoms[:, 1], atoms[:, 2], atoms[:, 6]
    dx = DIAMETER / resolution
    half = held_half_side(confine)
    grid = np.linspace(-half, half, samples)
    points = np.stack(np.meshgrid(grid, grid), axis=-1).reshape(-1, 2)
    distance, _ = cKDTree(np.c_[x, y]).query(points)
    centre = (START + travel) * DIAMETER
    outside = np.hypot(points[:, 0] - centre, points[:, 1]) > 0.5 * DIAMETER
    cell = (2.0 * half / (samples - 1)) ** 2
    return dict(volumes=dx * dx * jacobian.sum(),
                block=(2.0 * half) ** 2 - math.pi * DIAMETER ** 2 / 4.0,
                voids=float(((distance > 0.75 * dx) & outside).sum() * cell))


def main():
    parser = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    parser.add_argument("dump")
    parser.add_argument("travel", type=float)
    parser.add_argument("--resolution", type=int, default=10)
    parser.add_argument("--confine", type=float, default=8.0)
    args = parser.parse_args()
    a = areas(args.dump, args.travel, args.resolution, args.confine)
    print(f"sum of V0 J {a['volumes']:.6e} m^2; block less disc {a['block']:.6e} m^2; voids "
          f"{a['voids']:.6e} m^2 ({a['voids'] / DIAMETER ** 2:.2f} D^2); block less disc and "
          f"voids {a['block'] - a['voids']:.6e} m^2")


if __name__ == "__main__":
    main()
