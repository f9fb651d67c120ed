/* -*- c++ -*- ----------------------------------------------------------
   LAMMPS - Large-scale Atomic/Molecular Massively Parallel Simulator
   https://www.lammps.org/, Sandia National Laboratories
   LAMMPS development team: developers@lammps.org

   Copyright (2003) Sandia Corporation.  Under the terms of Contract
   DE-AC04-94AL85000 with Sandia Corporation, the U.S. Government retains
   certain rights in this software.  This software is distributed under
   the GNU General Public License.

   See the README file in the top-level LAMMPS directory.
------------------------------------------------------------------------- */

/* ----------------------------------------------------------------------
   Contributing authors: CSPH developers
------------------------------------------------------------------------- */

// One particle's row of the partner stencil and the operations on it that every form and pass
// shares: the incremental gradient of the current positions, two partners at a time.

#ifndef LMP_CSPH_STENCIL_ROW_H
#define LMP_CSPH_STENCIL_ROW_H

#include "csph_linalg.h"

namespace LAMMPS_NS {

// The partners of one owned atom: local indices (closest image) and their weights
struct CSPHStencilRow {
  int n;
  const int *index;
  const double *weights;    // planes of `capacity` values, one per weight, see CSPHLayout
  int capacity;
  // weight `at` of every partner, contiguous
  const double *plane(int at) const { return weights + at * capacity; }
  double weight(int k, int at) const { return weights[at * capacity + k]; }
};

// The loops over partners take two partners at a time, one in each lane of a 2-vector: the
// weights of a row are planes (FixCSPHPartners), so a pair of them loads at once. Each lane sums
// its own partners, and the two sums meet at the end; the order is fixed by the row, so the sums
// are the same on any number of processes and threads.
using Lanes = Eigen::Array2d;

// values k and k + 1 of a plane; past the last partner, 0
inline Lanes lanes(const double *plane, int k, bool both)
{
  return both ? Lanes(Eigen::Map<const Lanes>(plane + k)) : Lanes(plane[k], 0.0);
}

// the partner offsets of a pass: planes of d_x, d_y, d_z, with room for a second lane past the
// last partner
inline int offset_plane(const CSPHStencilRow &row)
{
  return row.capacity + 1;
}

/* ----------------------------------------------------------------------
   f_j = sum_k d_k (x) g_jk with d_k = x_k - x_j in the active directions and
   the identity in held ones, g_jk the three planes from `weights_at`; with
   KEEP the d_k are kept in `offsets` (planes of offset_plane(row) values)
------------------------------------------------------------------------- */

template <bool KEEP>
inline CSPH::Mat3 gradient_of(const CSPHStencilRow &row, double **x, int j, int weights_at,
                              const CSPH::ActiveDims &active, double *offsets)
{
  const CSPH::Vec3 moving = active.project(CSPH::Vec3::Ones());
  // the rows of x are contiguous (Memory::create): indexing from the first one saves a
  // dependent pointer load per partner
  const double *positions = x[0];
  const double *xj = x[j];
  const double *g[3] = {row.plane(weights_at), row.plane(weights_at + 1),
                        row.plane(weights_at + 2)};
  const int stride = offset_plane(row);
  Lanes sum[3][3];
  for (auto &line : sum)
    for (auto &value : line) value.setZero();
  for (int k = 0; k < row.n; k += 2) {
    const bool both = k + 1 < row.n;
    const double *xa = positions + 3 * row.index[k];
    const double *xb = both ? positions + 3 * row.index[k + 1] : xa;
    Lanes d[3], w[3];
    for (int a = 0; a < 3; a++) {
      d[a] = (Lanes(xa[a], xb[a]) - xj[a]) * moving[a];
      if (KEEP) Eigen::Map<Lanes>(offsets + a * stride + k) = d[a];
      w[a] = lanes(g[a], k, both);
    }
    for (int a = 0; a < 3; a++)
      for (int b = 0; b < 3; b++) sum[a][b] += d[a] * w[b];
  }
  CSPH::Mat3 f = active.held_identity();
  for (int a = 0; a < 3; a++)
    for (int b = 0; b < 3; b++) f(a, b) += sum[a][b].sum();
  return f;
}

}    // namespace LAMMPS_NS

#endif
