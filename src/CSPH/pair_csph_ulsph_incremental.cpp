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

#include "pair_csph_ulsph_incremental.h"

#include "atom.h"
#include "comm.h"
#include "csph_eta_stabilisation.h"
#include "error.h"
#include "fix_csph_partners.h"
#include "pair_csph_force_pass.h"
#include "update.h"

#include <cmath>

using namespace LAMMPS_NS;
using CSPH::ConstMapRow;
using CSPH::MapRow;
using CSPH::Mat3;

/* ---------------------------------------------------------------------- */

CSPHULIncremental::CSPHULIncremental(LAMMPS *lmp, PairCSPH &owner, const CSPH::Kernel &kernel,
                                     const CSPH::ActiveDims &active_) :
    CSPHULForm(lmp, owner),
    active(active_), adaptive(0.0), scale_support(false),
    eta_unit(new CSPHEtaStabilisation(lmp, kernel, active_)), largest_increment(0.0)
{
}

CSPHULIncremental::~CSPHULIncremental() = default;

/* ----------------------------------------------------------------------
   adaptive tol, eta value, hscale value, hframe lab|local, scale_support yes|no
------------------------------------------------------------------------- */

bool CSPHULIncremental::parse(const std::string &key, const std::string &value, int iarg)
{
  if (key == "hframe") {
    if (value != "lab" && value != "local")
      error->all(FLERR, iarg + 1, "{}: unknown hframe {}; expected lab or local", pair.command(),
                 value);
    eta_unit->local_frame = value == "local";
  } else if (key == "scale_support") {
    scale_support = utils::logical(FLERR, value, false, lmp) != 0;
  } else if (key == "adaptive") {
    adaptive = nonnegative(key, value, iarg);
  } else if (key == "eta") {
    eta_unit->eta = nonnegative(key, value, iarg);
  } else if (key == "hscale") {
    eta_unit->hscale = nonnegative(key, value, iarg, true);
  } else {
    return false;
  }
  return true;
}

/* ----------------------------------------------------------------------
   the two stabilisations exclude each other
------------------------------------------------------------------------- */

void CSPHULIncremental::check() const
{
  for (const char *key : {"hscale", "hframe"})
    if (eta_unit->eta == 0.0 && pair.given(key))
      error->all(FLERR, "{}: {} sets the eta stabilisation, which is off (eta 0)", pair.command(),
                 key);
  if (eta_unit->eta > 0.0 && pair.hourglass_coefficient() > 0.0 && pair.given("hourglass"))
    error->all(FLERR,
               "{}: eta and hourglass are alternative stabilisations; use hourglass 0 with eta",
               pair.command());
}

std::string CSPHULIncremental::settings_text() const
{
  return fmt::format("adaptive {} eta {} hscale {} hframe {} scale_support {}", adaptive,
                     eta_unit->eta, eta_unit->hscale, eta_unit->local_frame ? "local" : "lab",
                     scale_support ? "yes" : "no");
}

void CSPHULIncremental::write_settings(FILE *fp) const
{
  const double values[5] = {adaptive, double(scale_support), eta_unit->eta, eta_unit->hscale,
                            double(eta_unit->local_frame)};
  fwrite(values, sizeof(double), 5, fp);
}

void CSPHULIncremental::read_settings(FILE *fp)
{
  double values[5];
  read_values(fp, values, 5);
  adaptive = values[0];
  scale_support = values[1] != 0.0;
  eta_unit->eta = values[2];
  eta_unit->hscale = values[3];
  eta_unit->local_frame = values[4] != 0.0;
}

/* ---------------------------------------------------------------------- */

double CSPHULIncremental::eta() const
{
  return eta_unit->eta;
}

bool CSPHULIncremental::stabilised() const
{
  return eta_unit->eta > 0.0;
}

/* ----------------------------------------------------------------------
   F_r (9) and V_r (1) per particle, the eta weights w_k (3) and s_k (1)
------------------------------------------------------------------------- */

void CSPHULIncremental::declare(CSPHLayout &rows) const
{
  if (stabilised()) rows.hourglass = false;
  rows.form_planes = stabilised() ? 4 : 0;
  rows.form_values = 10;
}

/* ----------------------------------------------------------------------
   the first reference is the configuration x0: F_r = I
------------------------------------------------------------------------- */

void CSPHULIncremental::begin_reference()
{
  CSPHStencil &partners = pair.stencil();
  const int at = partners.layout().form_state();
  for (int i = 0; i < atom->nlocal; i++) MapRow(partners.values(i) + at).setIdentity();
  largest_increment = 0.0;
}

/* ----------------------------------------------------------------------
   F = f F_r of atom i (owned, or ghost after forward_deformation)
------------------------------------------------------------------------- */

void CSPHULIncremental::deformation_gradient(int i, double *F) const
{
  const CSPHStencil &partners = pair.stencil();
  const CSPHLayout &rows = partners.layout();
  const double *values = partners.values(i);
  MapRow{F} =
      ConstMapRow(values + rows.gradient_values()) * ConstMapRow(values + rows.form_state());
}

void CSPHULIncremental::forward_deformation()
{
  pair.store().forward_values(pair.stencil().layout().gradient_values(), 18);
}

/* ---------------------------------------------------------------------- */

void CSPHULIncremental::compute(int eflag, int vflag)
{
  const CSPHLayout &rows = pair.stencil().layout();
  if (!stabilised()) {
    CSPHHistoryForm form;
    form.history = rows.form_state();
    pair.run_pass(form, eflag, vflag);
  } else {
    CSPHEtaForm form;
    form.history = rows.form_state();
    form.weights_at = rows.form_weights();
    form.unit = eta_unit.get();
    eta_unit->standard_gradients(&pair, pair.stencil());
    pair.serial_pass(form, eflag);
    comm->reverse_comm(&pair, 9);
    // the stabilisation forces -eta sum_l Q_l g_li, as pairs +/- eta Q_l g_lk on k and l
    for (int l = 0; l < atom->nlocal; l++) {
      if (pair.stencil().count(l) == 0) continue;
      const Mat3 sum = -eta_unit->eta * ConstMapRow(eta_unit->sum(l));
      pair.scatter_stress(l, sum.data());
    }
    pair.virial_from_forces();
  }
  if (adaptive > 0.0) measure_increment();
}

/* ----------------------------------------------------------------------
   max |f - I| over all particles, for adaptive updates
------------------------------------------------------------------------- */

void CSPHULIncremental::measure_increment()
{
  const CSPHStencil &partners = pair.stencil();
  const int at = partners.layout().gradient_values();
  double largest = 0.0;
  for (int j = 0; j < atom->nlocal; j++)
    if (partners.count(j) > 0)
      largest = std::max(largest, (ConstMapRow(partners.values(j) + at) - Mat3::Identity()).norm());
  MPI_Allreduce(&largest, &largest_increment, 1, MPI_DOUBLE, MPI_MAX, world);
}

/* ----------------------------------------------------------------------
   the paper's update: F_r <- f F_r with the old operator, then partners and
   weights rebuilt in the current configuration with the current volumes:
   f = I afterwards
------------------------------------------------------------------------- */

CSPHULForm::Rebuilt CSPHULIncremental::rebuild()
{
  CSPHStencil &partners = pair.stencil();
  const CSPHLayout &rows = partners.layout();
  if (stabilised()) eta_unit->standard_gradients(&pair, partners);
  for (int j = 0; j < atom->nlocal; j++) {
    if (partners.count(j) == 0) continue;
    double *values = partners.values(j);
    const CSPHStencil::Row row = partners.row(j);
    const int weights_at = stabilised() ? rows.form_weights() : CSPHLayout::GRADIENT;
    Mat3 f = gradient_of<false>(row, atom->x, j, weights_at, active, nullptr);
    if (stabilised()) eta_unit->correct_gradient(j, row, weights_at, f);
    MapRow history(values + rows.form_state());
    const Mat3 F = f * history;
    const double J = F.determinant();
    if (!(J > 0.0))
      error->one(FLERR,
                 "{}: atom {} is inverted or undefined (J = {}) at the reference update "
                 "of step {}",
                 pair.command(), atom->tag[j], J, update->ntimestep);
    history = F;
    values[rows.form_state() + 9] = J * atom->vfrac[j];
  }
  pair.store().forward_values(rows.form_state() + 9, 1);
  volumes.resize(atom->nlocal + atom->nghost);
  for (size_t i = 0; i < volumes.size(); i++)
    volumes[i] = partners.values(i)[rows.form_state() + 9];
  CSPHStencil::Source current;
  current.search = current.fit = atom->x;
  current.volumes = volumes.data();
  current.list = candidates();
  current.rule = this;
  partners.build(current, pair.command());
  largest_increment = 0.0;
  Rebuilt counts;
  counts.rows = atom->natoms;
  return counts;
}

/* ----------------------------------------------------------------------
   with scale_support, the support follows the particle's volume change, so
   that a compressed or stretched region keeps its ratio of support to
   spacing, on which the paper's stabilisation strongly depends
------------------------------------------------------------------------- */

double CSPHULIncremental::support(int j, double type_support) const
{
  if (!scale_support) return type_support;
  const CSPHStencil &partners = pair.stencil();
  const double J = ConstMapRow(partners.values(j) + partners.layout().form_state()).determinant();
  return type_support * std::pow(J, 1.0 / active.count());
}

/* ---------------------------------------------------------------------- */

void CSPHULIncremental::extra_weights(int j, const CSPHBuiltRow &built, double *row)
{
  if (!stabilised()) return;
  const CSPHStencil &partners = pair.stencil();
  const CSPHLayout &rows = partners.layout();
  eta_unit->weights(j, built, row, partners.capacity(), rows.form_weights(),
                    partners.values(j) + rows.form_state(), *built.command);
}

/* ---------------------------------------------------------------------- */

int CSPHULIncremental::pack_forward_comm(int n, const int *list, double *buf)
{
  return eta_unit->pack_forward_comm(n, list, buf);
}

void CSPHULIncremental::unpack_forward_comm(int n, int first, const double *buf)
{
  eta_unit->unpack_forward_comm(n, first, buf);
}

int CSPHULIncremental::pack_reverse_comm(int n, int first, double *buf)
{
  return eta_unit->pack_reverse_comm(n, first, buf);
}

void CSPHULIncremental::unpack_reverse_comm(int n, const int *list, const double *buf)
{
  eta_unit->unpack_reverse_comm(n, list, buf);
}

/* ---------------------------------------------------------------------- */

double CSPHULIncremental::memory_usage() const
{
  return eta_unit->memory_usage() + double(volumes.capacity()) * sizeof(double);
}
