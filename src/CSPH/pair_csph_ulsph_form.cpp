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

#include "pair_csph_ulsph_form.h"

#include "comm.h"
#include "error.h"
#include "neigh_request.h"
#include "neighbor.h"
#include "pair_csph.h"

#include <cmath>

using namespace LAMMPS_NS;

/* ---------------------------------------------------------------------- */

CSPHULForm::CSPHULForm(LAMMPS *lmp, PairCSPH &owner) : Pointers(lmp), pair(owner), update_every(0)
{
}

/* ---------------------------------------------------------------------- */

bool CSPHULForm::parse(const std::string &, const std::string &, int)
{
  return false;
}

/* ---------------------------------------------------------------------- */

double CSPHULForm::nonnegative(const std::string &key, const std::string &value, int iarg,
                               bool positive) const
{
  const double number = utils::numeric(FLERR, value, false, lmp);
  if (!std::isfinite(number) || number < 0.0 || (positive && number == 0.0))
    error->all(FLERR, iarg + 1, "{}: {} must be {} and finite, got {}", pair.command(), key,
               positive ? "positive" : ">= 0", value);
  return number;
}

/* ---------------------------------------------------------------------- */

void CSPHULForm::read_values(FILE *fp, double *values, int n) const
{
  if (comm->me == 0) utils::sfread(FLERR, values, sizeof(double), n, fp, nullptr, error);
  MPI_Bcast(values, n, MPI_DOUBLE, 0, world);
}

/* ----------------------------------------------------------------------
   a form that rebuilds only some rows, or rarely (every 10 steps or more, or
   only adaptively), builds its list only when it rebuilds; the others ask
   for a regular list, cheaper there
------------------------------------------------------------------------- */

bool CSPHULForm::occasional_list() const
{
  return !every_row() || update_every == 0 || update_every >= 10;
}

/* ---------------------------------------------------------------------- */

void CSPHULForm::request_list()
{
  if ((update_every == 0 && !updates()) || bins()) return;
  if (!occasional_list()) {
    neighbor->add_request(&pair, NeighConst::REQ_FULL);
    return;
  }
  // built on the spot from current positions, as far as a regular list would reach
  auto request = neighbor->add_request(&pair, NeighConst::REQ_FULL | NeighConst::REQ_OCCASIONAL);
  request->set_cutoff(list_reach());
}

/* ---------------------------------------------------------------------- */

double CSPHULForm::list_reach() const
{
  return pair.largest_support() + list_margin();
}

/* ---------------------------------------------------------------------- */

const NeighList *CSPHULForm::candidates()
{
  if (bins()) return nullptr;
  if (occasional_list()) neighbor->build_one(pair.list);
  return pair.list;
}

/* ----------------------------------------------------------------------
   the forms without a reference deformation: F is the stored gradient
------------------------------------------------------------------------- */

void CSPHULForm::deformation_gradient(int i, double *F) const
{
  pair.PairCSPH::deformation_gradient(i, F);
}

void CSPHULForm::plastic_gradient(int i, double *F) const
{
  deformation_gradient(i, F);
}

void CSPHULForm::forward_deformation()
{
  pair.PairCSPH::forward_deformation();
}
