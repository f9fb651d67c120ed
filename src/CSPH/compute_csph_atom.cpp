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

#include "compute_csph_atom.h"

#include "atom.h"
#include "comm.h"
#include "csph_material.h"
#include "csph_minimum_image.h"
#include "csph_stencil.h"
#include "domain.h"
#include "error.h"
#include "force.h"
#include "memory.h"
#include "pair_csph.h"
#include "pair_csph_contact.h"
#include "update.h"

#include <cmath>

using namespace LAMMPS_NS;
using CSPH::Mat3;

static const char *const KEYWORDS =
    "J, F, stress, vonmises, energy, plastic_strain, plastic_work, partners, nonaffine, "
    "hourglass or overlap";

/* ----------------------------------------------------------------------
   compute ID group csph/atom keyword ...
------------------------------------------------------------------------- */

ComputeCSPHAtom::ComputeCSPHAtom(LAMMPS *lmp, int narg, char **arg) :
    Compute(lmp, narg, arg), ncolumns(0), nmax(0), midpoints(false), values(nullptr), pair(nullptr),
    contact(nullptr)
{
  if (narg < 4) utils::missing_cmd_args(FLERR, "compute csph/atom", error);
  int columns = 0;
  for (int iarg = 3; iarg < narg; iarg++) {
    const std::string key = arg[iarg];
    if (key == "J") {
      quantities.push_back(JACOBIAN);
      columns += 1;
    } else if (key == "F") {
      quantities.push_back(DEFGRAD);
      columns += 9;
    } else if (key == "stress") {
      quantities.push_back(STRESS);
      columns += 6;
    } else if (key == "vonmises") {
      quantities.push_back(VONMISES);
      columns += 1;
    } else if (key == "energy") {
      quantities.push_back(ENERGY);
      columns += 1;
    } else if (key == "partners") {
      quantities.push_back(PARTNERS);
      columns += 1;
    } else if (key == "nonaffine") {
      quantities.push_back(NONAFFINE);
      columns += 1;
    } else if (key == "plastic_strain") {
      quantities.push_back(PLASTIC_STRAIN);
      columns += 1;
    } else if (key == "plastic_work") {
      quantities.push_back(PLASTIC_WORK);
      columns += 1;
    } else if (key == "hourglass") {
      quantities.push_back(HOURGLASS);
      columns += 1;
      midpoints = true;
    } else if (key == "overlap") {
      quantities.push_back(OVERLAP);
      columns += 1;
    } else {
      error->all(FLERR, iarg, "Compute csph/atom: unknown keyword {}; expected {}", key, KEYWORDS);
    }
  }
  peratom_flag = 1;
  ncolumns = columns;
  size_peratom_cols = columns == 1 ? 0 : columns;
}

/* ---------------------------------------------------------------------- */

ComputeCSPHAtom::~ComputeCSPHAtom()
{
  memory->destroy(values);
}

/* ---------------------------------------------------------------------- */

void ComputeCSPHAtom::init()
{
  pair = PairCSPH::instance(lmp, "Compute csph/atom");
  contact = PairCSPHContact::find(lmp);
  for (const auto quantity : quantities)
    if (quantity == OVERLAP && !contact)
      error->all(FLERR, Error::NOLASTLINE, "Compute csph/atom overlap requires pair_style {}",
                 "csph/contact (a sub-style of pair_style hybrid/overlay)");
}

/* ---------------------------------------------------------------------- */

static Mat3 deformation(const PairCSPH *pair, int i)
{
  double F[9];
  pair->deformation_gradient(i, F);
  return CSPH::ConstMapRow(F);
}

/* ----------------------------------------------------------------------
   columns of owned atom i from the state of the last force evaluation
------------------------------------------------------------------------- */

void ComputeCSPHAtom::fill(int i, double *row) const
{
  const Mat3 F = deformation(pair, i);
  const CSPH::Material &law = pair->material(atom->type[i]);
  const double *plastic = pair->plastic_state(i);
  // a plastic particle's stress and energy at the end of the step: the return map from the
  // state of that step at the same gradient flows no further
  CSPH::ReturnMap map{};
  if (plastic) {
    double paired[9];
    pair->plastic_gradient(i, paired);
    map = law.plasticity().return_map(CSPH::ConstMapRow(paired), CSPH::unpack_plastic(plastic));
  }
  const auto cauchy = [&]() -> Mat3 {
    return plastic ? Mat3(map.kirchhoff / F.determinant()) : law.cauchy(F);
  };
  int n = 0;
  for (const auto quantity : quantities) {
    switch (quantity) {
      case JACOBIAN:
        row[n++] = F.determinant();
        break;
      case DEFGRAD:
        for (int a = 0; a < 3; a++)
          for (int b = 0; b < 3; b++) row[n++] = F(a, b);
        break;
      case STRESS: {
        const Mat3 sigma = cauchy();
        const int rows[6] = {0, 1, 2, 0, 0, 1}, cols[6] = {0, 1, 2, 1, 2, 2};
        for (int c = 0; c < 6; c++) row[n++] = sigma(rows[c], cols[c]);
      } break;
      case VONMISES:
        row[n++] = CSPH::von_mises(cauchy());
        break;
      case ENERGY:
        row[n++] = atom->vfrac[i] * (plastic ? map.elastic_energy : law.energy_density(F));
        break;
      case PLASTIC_STRAIN:
        row[n++] = plastic ? CSPH::plastic_strain(plastic) : 0.0;
        break;
      case PLASTIC_WORK:
        row[n++] = plastic ? CSPH::plastic_work(plastic) : 0.0;
        break;
      case PARTNERS:
        row[n++] = pair->stencil().count(i);
        break;
      case NONAFFINE:
        row[n++] = nonaffine(i, false);
        break;
      case HOURGLASS:
        row[n++] = nonaffine(i, true);
        break;
      case OVERLAP:
        row[n++] = contact->overlap(i);
        break;
    }
  }
}

/* ----------------------------------------------------------------------
   rms of the partner offsets that the deformation does not explain,
   sqrt(sum_k |dx_k - A_k dX_k|^2 / sum_k |dX_k|^2) with dX from x0:
   nonaffine: A_k = F_i, so also a smooth curvature counts (about
   |grad F| spacing / 2); hourglass: A_k = (F_i + F_k)/2, zero for every
   quadratic field where F is exact, so it sees the zero-energy modes only
------------------------------------------------------------------------- */

double ComputeCSPHAtom::nonaffine(int i, bool midpoint) const
{
  const Mat3 F = deformation(pair, i);
  double **x = atom->x;
  double **x0 = atom->x0;
  const CSPHStencil::Row partners = pair->stencil().row(i);
  double residual = 0.0, scale = 0.0;
  for (int k = 0; k < partners.n; k++) {
    const int m = partners.index[k];
    double initial[3] = {x0[m][0] - x0[i][0], x0[m][1] - x0[i][1], x0[m][2] - x0[i][2]};
    CSPH::minimum_image(domain, initial);
    const CSPH::Vec3 dX = pair->active_dims().project(CSPH::Vec3::Map(initial));
    const CSPH::Vec3 dx =
        pair->active_dims().project(CSPH::Vec3::Map(x[m]) - CSPH::Vec3::Map(x[i]));
    const Mat3 A = midpoint ? Mat3(0.5 * (F + deformation(pair, m))) : F;
    residual += (dx - A * dX).squaredNorm();
    scale += dX.squaredNorm();
  }
  return scale > 0.0 ? std::sqrt(residual / scale) : 0.0;
}

/* ---------------------------------------------------------------------- */

void ComputeCSPHAtom::compute_peratom()
{
  invoked_peratom = update->ntimestep;
  if (!pair) error->all(FLERR, "Compute csph/atom {} used before a run set it up", id);
  if (atom->nmax > nmax) {
    nmax = atom->nmax;
    memory->destroy(values);
    memory->create(values, nmax, ncolumns, "csph/atom:values");
    array_atom = values;
    vector_atom = values[0];    // rows of one column are contiguous
  }
  if (midpoints) pair->forward_deformation();
  const int *mask = atom->mask;
  for (int i = 0; i < atom->nlocal; i++) {
    if ((mask[i] & groupbit) && pair->member(i))
      fill(i, values[i]);
    else
      for (int c = 0; c < ncolumns; c++) values[i][c] = 0.0;
  }
}

/* ---------------------------------------------------------------------- */

double ComputeCSPHAtom::memory_usage()
{
  return (double) nmax * ncolumns * sizeof(double);
}
