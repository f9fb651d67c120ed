/* ----------------------------------------------------------------------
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

#include "csph_eta_stabilisation.h"

#include "atom.h"
#include "comm.h"
#include "csph_hessian.h"
#include "csph_minimum_image.h"
#include "domain.h"
#include "error.h"
#include "memory.h"
#include "pair.h"

#include <cmath>

using namespace LAMMPS_NS;
using CSPH::ConstMapRow;
using CSPH::MapRow;
using CSPH::Mat3;
using CSPH::Vec3;

/* ---------------------------------------------------------------------- */

CSPHEtaStabilisation::CSPHEtaStabilisation(LAMMPS *lmp, const CSPH::Kernel &kernel_,
                                           const CSPH::ActiveDims &active_) :
    Pointers(lmp),
    eta(0.0), hscale(1.0), local_frame(false), kernel(kernel_), active(active_), fstd(nullptr),
    qsum(nullptr), nmax(0)
{
}

/* ---------------------------------------------------------------------- */

CSPHEtaStabilisation::~CSPHEtaStabilisation()
{
  memory->destroy(fstd);
  memory->destroy(qsum);
}

/* ---------------------------------------------------------------------- */

void CSPHEtaStabilisation::grow()
{
  if (atom->nmax <= nmax) return;
  nmax = atom->nmax;
  memory->grow(fstd, nmax, 9, "csph/eta:fstd");
  memory->grow(qsum, nmax, 9, "csph/eta:qsum");
}

/* ----------------------------------------------------------------------
   stabilised weights w_jk = g_jk + eta Hhat_jk h and s_jk = g_jk . h
------------------------------------------------------------------------- */

void CSPHEtaStabilisation::weights(int j, const CSPHBuiltRow &built, double *row, int capacity,
                                   int at, const double *history, const std::string &command)
{
  const Vec3 h = stabilisation_vector(j, built, history, command);
  hessian_scratch.resize(built.n);
  const double rcond =
      CSPH::corrected_hessian_times(kernel, built.support, active, built.n, built.fit_offsets,
                                    built.volumes, h, hessian_scratch.data());
  if (rcond <= 0.0)
    error->one(FLERR, "{}: the second-moment matrix of the partners of atom {} is singular",
               command, atom->tag[j]);
  for (int k = 0; k < built.n; k++) {
    const CSPH::StabilisedWeights sw =
        CSPH::stabilised_weights(built.gradients[k], hessian_scratch[k], h, eta);
    for (int d = 0; d < 3; d++) row[(at + d) * capacity + k] = sw.w[d];
    row[(at + 3) * capacity + k] = sw.s;
  }
}

/* ----------------------------------------------------------------------
   h = hscale R/2 (e1 + e2 + e3) with e_i the laboratory axes (the paper's
   reading), or (hframe local) a frame of atom j's partners in the initial
   configuration X, turned with the rotation of F_r: e1 towards the nearest
   partner, e2 towards the nearest one more than 60 degrees from e1
   (orthogonalised), e3 = e1 x e2, ties to the lower atom ID; it depends
   neither on the orientation of the body nor on its deformation
------------------------------------------------------------------------- */

Vec3 CSPHEtaStabilisation::stabilisation_vector(int j, const CSPHBuiltRow &built,
                                                const double *history, const std::string &command)
{
  const double length = 0.5 * hscale * built.support;
  if (!local_frame) return active.project(Vec3::Constant(length));
  double **x0 = atom->x0;
  std::vector<Vec3> &initial = frame_scratch;
  initial.resize(built.n);
  for (int k = 0; k < built.n; k++) {
    double delta[3];
    for (int d = 0; d < 3; d++) delta[d] = x0[built.index[k]][d] - x0[j][d];
    CSPH::minimum_image(domain, delta);
    initial[k] = active.project(Vec3(delta[0], delta[1], delta[2]));
  }
  const auto nearest = [&](const auto &accept) {
    int best = -1;
    for (int k = 0; k < built.n; k++)
      if (accept(initial[k]) &&
          (best < 0 || initial[k].norm() < initial[best].norm() * (1.0 - 1.0e-9)))
        best = k;
    return best;
  };
  const Vec3 e1 = initial[nearest([](const Vec3 &) {
                    return true;
                  })].normalized();
  Vec3 h = e1;
  if (active.count() > 1) {
    const int second = nearest([&](const Vec3 &d) {
      return std::abs(d.normalized().dot(e1)) < 0.5;
    });
    if (second < 0)
      error->one(FLERR,
                 "{}: hframe local: atom {} has no partners in two directions at least 60 "
                 "degrees apart",
                 command, atom->tag[j]);
    const Vec3 e2 = (initial[second] - initial[second].dot(e1) * e1).normalized();
    h += e2;
    if (active.count() > 2) h += e1.cross(e2);
  }
  // the rotation of F_r = U S V^T is U V^T
  const Eigen::JacobiSVD<Mat3> svd(Mat3(ConstMapRow(history)),
                                   Eigen::ComputeFullU | Eigen::ComputeFullV);
  return length * (svd.matrixU() * svd.matrixV().transpose() * h);
}

/* ----------------------------------------------------------------------
   standard incremental gradient of the owned atoms and their ghosts, for the
   stabilised gradient of their partners; Q cleared for the force pass
------------------------------------------------------------------------- */

void CSPHEtaStabilisation::standard_gradients(Pair *pair, const CSPHStencil &stencil)
{
  grow();
  for (int l = 0; l < atom->nlocal; l++)
    MapRow{fstd[l]} =
        gradient_of<false>(stencil.row(l), atom->x, l, CSPHLayout::GRADIENT, active, nullptr);
  comm->forward_comm(pair, 9);
  for (int i = 0; i < atom->nlocal + atom->nghost; i++) MapRow(qsum[i]).setZero();
}

/* ---------------------------------------------------------------------- */

void CSPHEtaStabilisation::correct_gradient(int j, const CSPHStencil::Row &row, int at,
                                            Mat3 &f) const
{
  const ConstMapRow own(fstd[j]);
  for (int k = 0; k < row.n; k++)
    f.noalias() -= (eta * row.weight(k, at + 3)) * (ConstMapRow(fstd[row.index[k]]) - own);
}

/* ---------------------------------------------------------------------- */

void CSPHEtaStabilisation::accumulate(int j, const CSPHStencil::Row &row, int at,
                                      const Mat3 &stress)
{
  double self = 0.0;
  for (int k = 0; k < row.n; k++) {
    const double s = row.weight(k, at + 3);
    MapRow(qsum[row.index[k]]) += s * stress;
    self -= s;
  }
  MapRow(qsum[j]) += self * stress;
}

/* ---------------------------------------------------------------------- */

int CSPHEtaStabilisation::pack_forward_comm(int n, const int *list, double *buf) const
{
  int m = 0;
  for (int i = 0; i < n; i++)
    for (int c = 0; c < 9; c++) buf[m++] = fstd[list[i]][c];
  return m;
}

void CSPHEtaStabilisation::unpack_forward_comm(int n, int first, const double *buf)
{
  int m = 0;
  for (int i = first; i < first + n; i++)
    for (int c = 0; c < 9; c++) fstd[i][c] = buf[m++];
}

int CSPHEtaStabilisation::pack_reverse_comm(int n, int first, double *buf) const
{
  int m = 0;
  for (int i = first; i < first + n; i++)
    for (int c = 0; c < 9; c++) buf[m++] = qsum[i][c];
  return m;
}

void CSPHEtaStabilisation::unpack_reverse_comm(int n, const int *list, const double *buf)
{
  int m = 0;
  for (int i = 0; i < n; i++)
    for (int c = 0; c < 9; c++) qsum[list[i]][c] += buf[m++];
}

/* ---------------------------------------------------------------------- */

double CSPHEtaStabilisation::memory_usage() const
{
  return 18.0 * nmax * sizeof(double);
}
