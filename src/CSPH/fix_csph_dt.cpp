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

#include "fix_csph_dt.h"

#include "error.h"
#include "force.h"
#include "group.h"
#include "modify.h"
#include "output.h"
#include "pair_csph.h"
#include "pair_csph_contact.h"
#include "update.h"

#include <algorithm>
#include <cmath>
#include <cstring>

using namespace LAMMPS_NS;
using namespace FixConst;

/* ----------------------------------------------------------------------
   fix ID group csph/dt C [every N]
------------------------------------------------------------------------- */

FixCSPHDt::FixCSPHDt(LAMMPS *lmp, int narg, char **arg) :
    Fix(lmp, narg, arg), courant(0.0), pair(nullptr), contact(nullptr)
{
  if (narg < 4) utils::missing_cmd_args(FLERR, "fix csph/dt", error);
  courant = utils::numeric(FLERR, arg[3], false, lmp);
  if (!(courant > 0.0) || !std::isfinite(courant))
    error->all(FLERR, 3, "Fix csph/dt: Courant factor must be positive and finite, got {}", arg[3]);
  nevery = 0;
  for (int iarg = 4; iarg < narg; iarg += 2) {
    if (strcmp(arg[iarg], "every") != 0)
      error->all(FLERR, iarg, "Fix csph/dt: unknown keyword {}; expected every", arg[iarg]);
    if (iarg + 1 >= narg) utils::missing_cmd_args(FLERR, "fix csph/dt every", error);
    nevery = utils::inumeric(FLERR, arg[iarg + 1], false, lmp);
    if (nevery < 0)
      error->all(FLERR, iarg + 1, "Fix csph/dt: every must be >= 0, got {}", arg[iarg + 1]);
  }
  scalar_flag = 1;
  extscalar = 0;
  global_freq = 1;
}

/* ---------------------------------------------------------------------- */

int FixCSPHDt::setmask()
{
  return nevery > 0 ? END_OF_STEP : 0;
}

/* ---------------------------------------------------------------------- */

void FixCSPHDt::init()
{
  pair = PairCSPH::instance(lmp, "Fix csph/dt");
  contact = PairCSPHContact::find(lmp);
  if (utils::strmatch(update->integrate_style, "^respa"))
    error->all(FLERR, Error::NOLASTLINE, "Fix csph/dt does not support run_style respa");
}

/* ---------------------------------------------------------------------- */

void FixCSPHDt::setup(int /*vflag*/)
{
  apply(stable_dt());
}

/* ---------------------------------------------------------------------- */

void FixCSPHDt::end_of_step()
{
  apply(stable_dt());
}

/* ---------------------------------------------------------------------- */

double FixCSPHDt::stable_dt() const
{
  double crossing = pair->wave_crossing_time(groupbit);
  if (crossing <= 0.0)
    error->all(FLERR, "Fix csph/dt: group {} has no atoms", group->names[igroup]);
  // the penalty of pair_style csph/contact stiffens the particles that touch
  if (contact) {
    const double oscillation = contact->contact_time(groupbit);
    if (oscillation > 0.0) crossing = std::min(crossing, oscillation);
  }
  return courant * crossing;
}

/* ----------------------------------------------------------------------
   the same chain as fix dt/reset and the timestep command
------------------------------------------------------------------------- */

void FixCSPHDt::apply(double dt)
{
  if (dt == update->dt) return;
  update->update_time();
  update->dt = dt;
  update->dt_default = 0;
  if (force->pair) force->pair->reset_dt();
  for (const auto &ifix : modify->get_fix_list()) ifix->reset_dt();
  output->reset_dt();
}

/* ---------------------------------------------------------------------- */

double FixCSPHDt::compute_scalar()
{
  return update->dt;
}
