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
// incremental gradient by each particle's reference deformation F_r (incremental updated
// Lagrangian); ETA adds the stabilisation of Vidal, Bonet & Huerta (2007); HOURGLASS the
// variational hourglass penalty (csph_hourglass.h). All are template parameters so that a
// scene pays only for what it asks for.

#include "pair_csph.h"

#include "atom.h"
#include "comm.h"
#include "csph_eta_stabilisation.h"
#include "csph_hourglass.h"
#include "csph_material.h"
#include "error.h"
#include "update.h"

#include <vector>

using namespace LAMMPS_NS;
using CSPH::Mat3;
using CSPH::Vec3;
using MapRow = Eigen::Map<CSPH::RowMajor3>;
using ConstMapRow = Eigen::Map<const CSPH::RowMajor3>;

/* ----------------------------------------------------------------------
   f_j = sum_k d_k (x) g_jk with d_k = x_k - x_j in the active directions and
   the identity in held ones; with KEEP the d_k are kept in `offsets` (3 per
   partner) for the scatter
------------------------------------------------------------------------- */

template <bool KEEP>
static Mat3 gradient_of(const CSPHStencil::Row &row, double **x, int j, int weights_at,
                        const CSPH::ActiveDims &active, double *offsets)
{
  const Vec3 moving = active.project(Vec3::Ones());
  const Vec3 xj = Vec3::Map(x[j]);
  Mat3 f = active.held_identity();
  for (int k = 0; k < row.n; k++) {
    const Vec3 offset = (Vec3::Map(x[row.index[k]]) - xj).cwiseProduct(moving);
    if (KEEP) Vec3::Map(offsets + 3 * k) = offset;
    f.noalias() += offset * Vec3::Map(row.gradient(k) + weights_at).transpose();
  }
  return f;
}

/* ----------------------------------------------------------------------
   sum_k c w_k |d_k|^2, for the hourglass energy
------------------------------------------------------------------------- */

static double scaled_squares(const CSPHStencil::Row &row, int at, const double *offset_values)
{
  double sum = 0.0;
  for (int k = 0; k < row.n; k++)
    sum += row.weight(k, at) * Vec3::Map(offset_values + 3 * k).squaredNorm();
  return sum;
}

/* ---------------------------------------------------------------------- */

void PairCSPH::current_gradient(int j, double *f_rows)
{
  const CSPHLayout &rows = partners->layout();
  const CSPHStencil::Row row = partners->row(j);
  Mat3 f = gradient_of<false>(row, atom->x, j, rows.eta ? rows.eta_weights() : CSPHLayout::GRADIENT,
                              *active, nullptr);
  if (rows.eta) eta_unit->correct_gradient(j, row, rows.eta_weights(), f);
  MapRow{f_rows} = f;
}

/* ----------------------------------------------------------------------
   one pass per owned member j: f_j, F (= f_j F_r with HISTORY), stress and
   energy, then the pair forces -/+ (S_j g_jk [+ c w_jk d_k]) on partner k and
   on j (ghost forces are summed back by reverse communication), so linear
   momentum is conserved exactly
------------------------------------------------------------------------- */

template <bool HISTORY, bool ETA, bool HOURGLASS> void PairCSPH::force_pass(int eflag)
{
  const int *type = atom->type;
  const double *vfrac = atom->vfrac;
  const CSPHLayout &rows = partners->layout();
  const int grad_at = ETA ? rows.eta_weights() : CSPHLayout::GRADIENT;
  max_increment = 0.0;

  for (int j = 0; j < atom->nlocal; j++) {
    const CSPHStencil::Row row = partners->row(j);
    if (row.n == 0) continue;
    if (HOURGLASS) offset_scratch.resize(3 * row.n);
    Mat3 f = gradient_of<HOURGLASS>(row, atom->x, j, grad_at, *active, offset_scratch.data());
    if (ETA) eta_unit->correct_gradient(j, row, rows.eta_weights(), f);
    const double *values = partners->values(j);
    const Mat3 F = HISTORY ? Mat3(f * ConstMapRow(values + rows.history_values())) : f;
    // deformation since the last reference update, for adaptive updates
    if (HISTORY && track_increment)
      max_increment = std::max(max_increment, (f - Mat3::Identity()).norm());
    const double J = F.determinant();
    if (!(J > 0.0))
      error->one(FLERR,
                 "{}: atom {} is inverted or undefined (J = {}) at step {}: reduce the "
                 "time step or the loading",
                 command(), atom->tag[j], J, update->ntimestep);
    MapRow{defgrad[j]} = F;
    if (rows.metric) MapRow(partners->values(j) + rows.last_gradient_values()) = F;
    atom->rho[j] = atom->rmass[j] / (J * vfrac[j]);

    const CSPH::Material &law = materials[type[j]];
    // V0 P F_r^T = V_r P_r: the stress that the incremental weights act on
    Mat3 stress = vfrac[j] * law.first_piola(F);
    if (HISTORY) stress = stress * ConstMapRow(values + rows.history_values()).transpose();
    double energy = eflag ? vfrac[j] * law.energy_density(F) : 0.0;
    if (HOURGLASS) {
      const ConstMapRow scaled_moment(values + CSPHLayout::SCALED_MOMENT);
      stress += CSPH::hourglass_stress(f, scaled_moment);
      if (eflag)
        energy += CSPH::hourglass_energy(
            scaled_squares(row, rows.hourglass_weight(), offset_scratch.data()), f, scaled_moment);
    }
    if (eflag_global) eng_vdwl += energy;
    if (eflag_atom) eatom[j] += energy;
    if (ETA) eta_unit->accumulate(j, row, rows.eta_weights(), stress);
    scatter<HOURGLASS>(j, row, stress.data(), grad_at, offset_scratch.data());
  }
}

template void PairCSPH::force_pass<false, false, false>(int);
template void PairCSPH::force_pass<false, false, true>(int);
template void PairCSPH::force_pass<true, false, false>(int);
template void PairCSPH::force_pass<true, false, true>(int);
template void PairCSPH::force_pass<true, true, false>(int);

/* ----------------------------------------------------------------------
   the pair forces of owned member j: p_k = S g_k [+ c w_k d_k] with the
   weights g_k at `weights_at` (S column-major); -p_k on partner k, +p_k on j
------------------------------------------------------------------------- */

template <bool BONDS>
void PairCSPH::scatter(int j, const CSPHStencil::Row &row, const double *stress_values,
                       int weights_at, const double *offsets)
{
  double **x = atom->x;
  double **f = atom->f;
  const int nlocal = atom->nlocal;
  const bool tally_virial = vflag_global || vflag_atom;
  const int bond_at = partners->layout().hourglass_weight();
  // a copy, so that the writes to f cannot make the compiler reload it
  const Mat3 stress = Eigen::Map<const Mat3>(stress_values);
  for (int k = 0; k < row.n; k++) {
    const int m = row.index[k];
    Vec3 force = stress * Vec3::Map(row.gradient(k) + weights_at);
    if (BONDS) force += row.weight(k, bond_at) * Vec3::Map(offsets + 3 * k);
    for (int d = 0; d < 3; d++) {
      f[m][d] -= force[d];
      f[j][d] += force[d];
    }
    if (tally_virial)
      ev_tally_xyz(j, m, nlocal, 1, 0.0, 0.0, force[0], force[1], force[2], x[j][0] - x[m][0],
                   x[j][1] - x[m][1], x[j][2] - x[m][2]);
  }
}

/* ----------------------------------------------------------------------
   the paper's stabilisation forces -eta sum_l Q_l g_li, as pairs +/- eta
   Q_l g_lk on k and l; needs the complete Q of the owned particles
   (reverse-communicated)
------------------------------------------------------------------------- */

void PairCSPH::stabilisation_force_pass(double eta)
{
  for (int l = 0; l < atom->nlocal; l++) {
    if (partners->count(l) == 0) continue;
    const Mat3 sum = -eta * ConstMapRow(eta_unit->sum(l));
    scatter<false>(l, partners->row(l), sum.data(), CSPHLayout::GRADIENT, nullptr);
  }
}
