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

#include "pair_csph_tlsph.h"

#include "atom.h"
#include "error.h"
#include "fix_csph_partners.h"
#include "neighbor.h"
#include "update.h"

using namespace LAMMPS_NS;
using CSPH::Mat3;
using CSPH::Vec3;

/* ---------------------------------------------------------------------- */

PairCSPHTLSPH::PairCSPHTLSPH(LAMMPS *lmp) : PairCSPH(lmp) {}

/* ----------------------------------------------------------------------
   one pass per owned particle j: F_j from its partners, then the pair
   forces -/+ V0_j P_j G_jk on partner k and on j (ghosts summed back by
   reverse communication), so linear momentum is conserved exactly
------------------------------------------------------------------------- */

void PairCSPHTLSPH::compute(int eflag, int vflag)
{
  ev_init(eflag, vflag);
  if (neighbor->ago == 0) refresh_partner_indices();
  grow_state();

  double **x = atom->x;
  double **f = atom->f;
  const int *type = atom->type;
  const double *vfrac = atom->vfrac;
  const int nlocal = atom->nlocal;
  const Mat3 held = active.held_identity();
  const Vec3 moving = active.project(Vec3::Ones());
  const bool tally_virial = vflag_global || vflag_atom;

  for (int j = 0; j < nlocal; j++) {
    const int n = fix_partners->npartner[j];
    const int *index = partner_indices(j);
    const double *weight = fix_partners->weight[j];
    const Vec3 xj(x[j][0], x[j][1], x[j][2]);

    Mat3 F = held;
    for (int k = 0; k < n; k++) {
      const double *xk = x[index[k]];
      const Vec3 offset = (Vec3(xk[0], xk[1], xk[2]) - xj).cwiseProduct(moving);
      F.noalias() += offset * Vec3::Map(weight + 3 * k).transpose();
    }
    const double J = F.determinant();
    if (!(J > 0.0))
      error->one(FLERR,
                 "{}: atom {} is inverted or undefined (J = {}) at step {}: reduce the "
                 "time step or the loading",
                 command(), atom->tag[j], J, update->ntimestep);
    Eigen::Map<Eigen::Matrix<double, 3, 3, Eigen::RowMajor>> stored_F(defgrad[j]);
    stored_F = F;
    set_rho(j, J);

    const CSPH::Material &law = materials[type[j]];
    const Mat3 stress = vfrac[j] * law.first_piola(F);
    if (eflag) {
      const double energy = vfrac[j] * law.energy_density(F);
      if (eflag_global) eng_vdwl += energy;
      if (eflag_atom) eatom[j] += energy;
    }
    for (int k = 0; k < n; k++) {
      const int m = index[k];
      const Vec3 force = stress * Vec3::Map(weight + 3 * k);
      for (int d = 0; d < 3; d++) {
        f[m][d] -= force[d];
        f[j][d] += force[d];
      }
      if (tally_virial)
        ev_tally_xyz(j, m, nlocal, 1, 0.0, 0.0, force[0], force[1], force[2], x[j][0] - x[m][0],
                     x[j][1] - x[m][1], x[j][2] - x[m][2]);
    }
  }
  if (vflag_fdotr) virial_fdotr_compute();
}
