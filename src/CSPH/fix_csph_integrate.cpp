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

#include "fix_csph_integrate.h"

#include "atom.h"
#include "comm.h"
#include "csph_linalg.h"
#include "csph_time_step.h"
#include "domain.h"
#include "error.h"
#include "force.h"
#include "modify.h"
#include "pair_csph.h"
#include "update.h"

using namespace LAMMPS_NS;
using namespace FixConst;

/* ---------------------------------------------------------------------- */

FixCSPHIntegrate::FixCSPHIntegrate(LAMMPS *lmp, int narg, char **arg) :
    Fix(lmp, narg, arg), dtv(0.0), dtf(0.0), moving{true, true, true}
{
  if (narg > 3) error->all(FLERR, 3, "Fix csph/integrate: unexpected argument {}", arg[3]);
  if (!atom->rmass_flag) error->all(FLERR, "Fix csph/integrate requires per-atom masses (rmass)");
  time_integrate = 1;
}

/* ---------------------------------------------------------------------- */

int FixCSPHIntegrate::setmask()
{
  return INITIAL_INTEGRATE | FINAL_INTEGRATE;
}

/* ---------------------------------------------------------------------- */

void FixCSPHIntegrate::init()
{
  if (utils::strmatch(update->integrate_style, "^respa"))
    error->all(FLERR, Error::NOLASTLINE, "Fix csph/integrate does not support run_style respa");
  reset_dt();
  const PairCSPH *pair = PairCSPH::instance(lmp, "Fix csph/integrate");
  for (int d = 0; d < 3; d++) moving[d] = pair->active_dims()[d];
  if (domain->dimension == 2) moving[2] = false;
}

/* ----------------------------------------------------------------------
   a fixed time step past the stable limit of csph_time_step.h is worth a
   warning
------------------------------------------------------------------------- */

void FixCSPHIntegrate::setup(int /*vflag*/)
{
  // fix csph/dt sets the step itself, possibly after this setup
  if (!modify->get_fix_by_style("^csph/dt").empty()) return;
  const PairCSPH *pair = PairCSPH::instance(lmp, "Fix csph/integrate");
  const double crossing = pair->wave_crossing_time(groupbit);
  if (crossing > 0.0 && update->dt > CSPH::STABLE_COURANT * crossing && comm->me == 0)
    error->warning(FLERR,
                   "Fix csph/integrate: time step {:.4g} is {:.3g} wave crossing times {:.4g} "
                   "of the shortest partner distance; explicit CSPH is stable only up to about "
                   "{} (fix csph/dt): reduce it or use fix csph/dt",
                   update->dt, update->dt / crossing, crossing, CSPH::STABLE_COURANT);
}

/* ---------------------------------------------------------------------- */

void FixCSPHIntegrate::reset_dt()
{
  dtv = update->dt;
  dtf = 0.5 * update->dt * force->ftm2v;
}

/* ---------------------------------------------------------------------- */

void FixCSPHIntegrate::kick()
{
  double **v = atom->v;
  double **f = atom->f;
  const double *rmass = atom->rmass;
  const int *mask = atom->mask;
  for (int i = 0; i < atom->nlocal; i++) {
    if (!(mask[i] & groupbit)) continue;
    const double dtfm = dtf / rmass[i];
    for (int d = 0; d < 3; d++)
      if (moving[d]) v[i][d] += dtfm * f[i][d];
  }
}

/* ---------------------------------------------------------------------- */

void FixCSPHIntegrate::drift()
{
  double **x = atom->x;
  double **v = atom->v;
  const int *mask = atom->mask;
  for (int i = 0; i < atom->nlocal; i++) {
    if (!(mask[i] & groupbit)) continue;
    for (int d = 0; d < 3; d++)
      if (moving[d]) x[i][d] += dtv * v[i][d];
  }
}

/* ---------------------------------------------------------------------- */

void FixCSPHIntegrate::initial_integrate(int /*vflag*/)
{
  kick();
  drift();
}

/* ---------------------------------------------------------------------- */

void FixCSPHIntegrate::final_integrate()
{
  kick();
}
