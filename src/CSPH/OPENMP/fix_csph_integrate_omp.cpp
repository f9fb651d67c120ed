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

#include "fix_csph_integrate_omp.h"

#include "atom.h"

#include "omp_compat.h"

using namespace LAMMPS_NS;

/* ---------------------------------------------------------------------- */

void FixCSPHIntegrateOMP::kick()
{
  double *const *const v = atom->v;
  const double *const *const f = atom->f;
  const double *const rmass = atom->rmass;
  const int *const mask = atom->mask;
  const int nlocal = atom->nlocal;
#if defined(_OPENMP)
#pragma omp parallel for LMP_DEFAULT_NONE LMP_SHARED(v, f, rmass, mask, nlocal) schedule(static)
#endif
  for (int i = 0; i < nlocal; i++) {
    if (!(mask[i] & groupbit)) continue;
    const double dtfm = dtf / rmass[i];
    for (int d = 0; d < 3; d++)
      if (moving[d]) v[i][d] += dtfm * f[i][d];
  }
}

/* ---------------------------------------------------------------------- */

void FixCSPHIntegrateOMP::drift()
{
  double *const *const x = atom->x;
  const double *const *const v = atom->v;
  const int *const mask = atom->mask;
  const int nlocal = atom->nlocal;
#if defined(_OPENMP)
#pragma omp parallel for LMP_DEFAULT_NONE LMP_SHARED(x, v, mask, nlocal) schedule(static)
#endif
  for (int i = 0; i < nlocal; i++) {
    if (!(mask[i] & groupbit)) continue;
    for (int d = 0; d < 3; d++)
      if (moving[d]) x[i][d] += dtv * v[i][d];
  }
}
