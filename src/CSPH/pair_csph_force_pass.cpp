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

// The per-step force computation shared by the CSPH pair styles. HISTORY multiplies the
// incremental gradient by each particle's reference deformation F_r (updated Lagrangian);
// STABILISED adds the eta-stabilisation (Vidal, Bonet & Huerta 2007). Both are template
// parameters so that a scene pays only for what it asks for.

#include "pair_csph.h"

#include "atom.h"
#include "comm.h"
#include "error.h"
#include "fix_csph_partners.h"
#include "update.h"

using namespace LAMMPS_NS;
using CSPH::Mat3;
using CSPH::Vec3;

using CSPH::RowMajor3;
using MapRow = Eigen::Map<RowMajor3>;
using ConstMapRow = Eigen::Map<const RowMajor3>;

// position of the stabilised weights w_jk and s_jk in a partner's row of weights
static constexpr int W_AT = 3, S_AT = 6;

/* ----------------------------------------------------------------------
   f_j = sum_k (x_k - x_j) (x) w_jk [- eta sum_k s_jk (fstd_k - fstd_j)],
   the identity in held directions; w = g unless stabilised
------------------------------------------------------------------------- */

Mat3 PairCSPH::incremental_gradient(int j, bool stabilised, double eta) const
{
  double **x = atom->x;
  const int n = fix_partners->npartner[j];
  const int stride = fix_partners->weights_per_partner();
  const int *index = partner_indices(j);
  const double *row = fix_partners->weight[j];
  const Vec3 moving = active.project(Vec3::Ones());
  const Vec3 xj = Vec3::Map(x[j]);
  const int w_at = stabilised ? W_AT : 0;
  Mat3 f = active.held_identity();
  for (int k = 0; k < n; k++) {
    const Vec3 offset = (Vec3::Map(x[index[k]]) - xj).cwiseProduct(moving);
    f.noalias() += offset * Vec3::Map(row + stride * k + w_at).transpose();
  }
  if (stabilised) {
    const ConstMapRow own(fstd[j]);
    for (int k = 0; k < n; k++)
      f.noalias() -= (eta * row[stride * k + S_AT]) * (ConstMapRow(fstd[index[k]]) - own);
  }
  return f;
}

/* ----------------------------------------------------------------------
   one pass per owned particle j: its deformation, stress and energy, then
   the pair forces -/+ S_j w_jk on partner k and on j (ghost forces are summed
   back by reverse communication), so linear momentum is conserved exactly;
   stabilised: also the sums Q_l = sum_j s_jl S_j for stabilisation_forces()
------------------------------------------------------------------------- */

template <bool HISTORY, bool STABILISED> void PairCSPH::force_pass(int eflag, double eta)
{
  double **x = atom->x;
  double **f = atom->f;
  const int *type = atom->type;
  const double *vfrac = atom->vfrac;
  const int nlocal = atom->nlocal;
  const int stride = fix_partners->weights_per_partner();
  const int w_at = STABILISED ? W_AT : 0;
  const bool tally_virial = vflag_global || vflag_atom;
  if (STABILISED)
    for (int i = 0; i < nlocal + atom->nghost; i++) MapRow(qsum[i]).setZero();
  max_increment = 0.0;

  for (int j = 0; j < nlocal; j++) {
    const int n = fix_partners->npartner[j];
    const int *index = partner_indices(j);
    const double *row = fix_partners->weight[j];

    const Mat3 increment = incremental_gradient(j, STABILISED, eta);
    Mat3 F = increment;
    if (HISTORY) {
      F = increment * ConstMapRow(fix_partners->history[j]);
      max_increment = std::max(max_increment, (increment - Mat3::Identity()).norm());
    }
    const double J = F.determinant();
    if (!(J > 0.0))
      error->one(FLERR,
                 "{}: atom {} is inverted or undefined (J = {}) at step {}: reduce the "
                 "time step or the loading",
                 command(), atom->tag[j], J, update->ntimestep);
    MapRow{defgrad[j]} = F;
    set_rho(j, J);

    const CSPH::Material &law = materials[type[j]];
    // V0 P F_r^T = V_r P_r: the stress that the incremental weights act on
    Mat3 stress = vfrac[j] * law.first_piola(F);
    if (HISTORY) stress = stress * ConstMapRow(fix_partners->history[j]).transpose();
    if (eflag) {
      const double energy = vfrac[j] * law.energy_density(F);
      if (eflag_global) eng_vdwl += energy;
      if (eflag_atom) eatom[j] += energy;
    }
    if (STABILISED) {
      double self = 0.0;
      for (int k = 0; k < n; k++) {
        const double s = row[stride * k + S_AT];
        MapRow(qsum[index[k]]) += s * stress;
        self -= s;
      }
      MapRow(qsum[j]) += self * stress;
    }
    for (int k = 0; k < n; k++) {
      const int m = index[k];
      const Vec3 force = stress * Vec3::Map(row + stride * k + w_at);
      for (int d = 0; d < 3; d++) {
        f[m][d] -= force[d];
        f[j][d] += force[d];
      }
      if (tally_virial)
        ev_tally_xyz(j, m, nlocal, 1, 0.0, 0.0, force[0], force[1], force[2], x[j][0] - x[m][0],
                     x[j][1] - x[m][1], x[j][2] - x[m][2]);
    }
  }
}

template void PairCSPH::force_pass<false, false>(int, double);
template void PairCSPH::force_pass<true, false>(int, double);
template void PairCSPH::force_pass<true, true>(int, double);

/* ----------------------------------------------------------------------
   standard incremental gradient of the owned particles and their ghosts, for
   the stabilised gradient of their partners
------------------------------------------------------------------------- */

void PairCSPH::standard_gradients()
{
  for (int l = 0; l < atom->nlocal; l++) MapRow{fstd[l]} = incremental_gradient(l, false, 0.0);
  comm_stage = COMM_GRADIENT;
  comm->forward_comm(this, 9);
}

/* ----------------------------------------------------------------------
   the forces -eta sum_l Q_l g_li, as pairs +/- eta Q_l g_lk on k and l;
   needs the complete Q of the owned particles (reverse-communicated)
------------------------------------------------------------------------- */

void PairCSPH::stabilisation_forces(double eta)
{
  double **x = atom->x;
  double **f = atom->f;
  const int nlocal = atom->nlocal;
  const int stride = fix_partners->weights_per_partner();
  const bool tally_virial = vflag_global || vflag_atom;
  for (int l = 0; l < nlocal; l++) {
    const int n = fix_partners->npartner[l];
    const int *index = partner_indices(l);
    const double *row = fix_partners->weight[l];
    const Mat3 sum = eta * ConstMapRow(qsum[l]);
    for (int k = 0; k < n; k++) {
      const int m = index[k];
      const Vec3 force = sum * Vec3::Map(row + stride * k);
      for (int d = 0; d < 3; d++) {
        f[m][d] += force[d];
        f[l][d] -= force[d];
      }
      if (tally_virial)
        ev_tally_xyz(l, m, nlocal, 1, 0.0, 0.0, -force[0], -force[1], -force[2], x[l][0] - x[m][0],
                     x[l][1] - x[m][1], x[l][2] - x[m][2]);
    }
  }
}

/* ---------------------------------------------------------------------- */

int PairCSPH::pack_forward_comm(int n, int *list, double *buf, int /*pbc_flag*/, int * /*pbc*/)
{
  int m = 0;
  for (int i = 0; i < n; i++) {
    const int j = list[i];
    if (comm_stage == COMM_VOLUME)
      buf[m++] = volume_at_update[j];
    else
      for (int c = 0; c < 9; c++) buf[m++] = fstd[j][c];
  }
  return m;
}

/* ---------------------------------------------------------------------- */

void PairCSPH::unpack_forward_comm(int n, int first, double *buf)
{
  int m = 0;
  for (int i = first; i < first + n; i++) {
    if (comm_stage == COMM_VOLUME)
      volume_at_update[i] = buf[m++];
    else
      for (int c = 0; c < 9; c++) fstd[i][c] = buf[m++];
  }
}

/* ---------------------------------------------------------------------- */

int PairCSPH::pack_reverse_comm(int n, int first, double *buf)
{
  int m = 0;
  for (int i = first; i < first + n; i++)
    for (int c = 0; c < 9; c++) buf[m++] = qsum[i][c];
  return m;
}

/* ---------------------------------------------------------------------- */

void PairCSPH::unpack_reverse_comm(int n, int *list, double *buf)
{
  int m = 0;
  for (int i = 0; i < n; i++)
    for (int c = 0; c < 9; c++) qsum[list[i]][c] += buf[m++];
}
