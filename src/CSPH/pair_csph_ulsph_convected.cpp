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

#include "pair_csph_ulsph_convected.h"

#include "atom.h"
#include "csph_convected.h"
#include "csph_hourglass.h"
#include "csph_material.h"
#include "error.h"
#include "fix_csph_partners.h"
#include "pair_csph_force_pass.h"

using namespace LAMMPS_NS;
using CSPH::ConstMapRow;
using CSPH::MapRow;
using CSPH::Mat3;
using CSPH::Vec3;

// the log-stretch of a stencil since its weights were renewed past which they are renewed
static constexpr double DEFAULT_REWEIGHT = 0.3;

/* ---------------------------------------------------------------------- */

CSPHULConvected::CSPHULConvected(LAMMPS *lmp, PairCSPH &owner, const CSPH::ActiveDims &active_) :
    CSPHULForm(lmp, owner), active(active_), reweight(DEFAULT_REWEIGHT), renewed(0),
    rebuilding(false)
{
}

bool CSPHULConvected::parse(const std::string &key, const std::string &value, int iarg)
{
  if (key != "reweight") return false;
  reweight = nonnegative(key, value, iarg);
  return true;
}

std::string CSPHULConvected::settings_text() const
{
  return fmt::format("reweight {}", reweight);
}

void CSPHULConvected::write_settings(FILE *fp) const
{
  fwrite(&reweight, sizeof(double), 1, fp);
}

void CSPHULConvected::read_settings(FILE *fp)
{
  read_values(fp, &reweight, 1);
}

// a plastic material limits the penalty as csph/tlsph does
double CSPHULConvected::default_hourglass_yield() const
{
  return CSPH::DEFAULT_HOURGLASS_YIELD;
}

/* ----------------------------------------------------------------------
   per particle F_r (9) and the stretch Q of its stencil since its weights
   were renewed (9); per partner the rest offset (3) and the weight (1)
------------------------------------------------------------------------- */

void CSPHULConvected::declare(CSPHLayout &rows) const
{
  rows.form_planes = 4;
  rows.form_values = 18;
}

void CSPHULConvected::begin_reference()
{
  CSPHStencil &partners = pair.stencil();
  const int at = partners.layout().form_state();
  for (int i = 0; i < atom->nlocal; i++) {
    MapRow(partners.values(i) + at).setIdentity();
    MapRow(partners.values(i) + at + 9).setIdentity();
  }
}

/* ---------------------------------------------------------------------- */

void CSPHULConvected::compute(int eflag, int vflag)
{
  CSPHConvectedForm form;
  form.history = pair.stencil().layout().form_state();
  pair.run_pass(form, eflag, vflag);
}

void CSPHULConvected::deformation_gradient(int i, double *F) const
{
  const CSPHStencil &partners = pair.stencil();
  const CSPHLayout &rows = partners.layout();
  const double *values = partners.values(i);
  MapRow{F} =
      ConstMapRow(values + rows.gradient_values()) * ConstMapRow(values + rows.form_state());
}

// the plastic state is pushed forward at every update: it pairs with f
void CSPHULConvected::plastic_gradient(int i, double *F) const
{
  pair.PairCSPH::deformation_gradient(i, F);
}

void CSPHULConvected::forward_deformation()
{
  pair.store().forward_values(pair.stencil().layout().gradient_values(), 18);
}

/* ----------------------------------------------------------------------
   every row rebuilt in the current configuration (CSPHStencil::build calls
   fit() for each)
------------------------------------------------------------------------- */

CSPHULForm::Rebuilt CSPHULConvected::rebuild()
{
  renewed = 0;
  CSPHStencil::Source current;
  current.search = current.fit = atom->x;
  current.volumes = atom->vfrac;
  current.list = candidates();
  current.rule = this;
  Rebuilt counts;
  rebuilding = true;
  const bigint local = pair.stencil().build(current, pair.command());
  rebuilding = false;
  MPI_Allreduce(&local, &counts.kept, 1, MPI_LMP_BIGINT, MPI_SUM, world);
  MPI_Allreduce(&renewed, &counts.renewed, 1, MPI_LMP_BIGINT, MPI_SUM, world);
  counts.rows = atom->natoms - counts.kept;
  return counts;
}

/* ----------------------------------------------------------------------
   the new row of owned atom j from the partners found in the current
   configuration; a row that would be ill-conditioned keeps its partners
------------------------------------------------------------------------- */

double CSPHULConvected::fit(int j, const CSPHFound &found, bool, bool &stored)
{
  const int stretch_at = pair.stencil().layout().form_state() + 9;
  const Mat3 pushed = push_state(j) * ConstMapRow(pair.stencil().values(j) + stretch_at);
  Mat3 stretch = pushed;
  convect_row(j, found, stretch);
  const double rcond = write_row(j, stretch, false);
  if (rcond >= CSPHStencil::RCOND_WARN) return rcond;
  stored = false;
  keep_row();
  return write_row(j, pushed, true);
}

/* ----------------------------------------------------------------------
   f of the old row at the current positions; F_r <- f F_r, a plastic state
   pushed forward, and the old row with its rest offsets pushed forward
------------------------------------------------------------------------- */

Mat3 CSPHULConvected::push_state(int j)
{
  CSPHStencil &partners = pair.stencil();
  const CSPHLayout &rows = partners.layout();
  const CSPHStencil::Row row = partners.row(j);
  const Mat3 f = gradient_of<false>(row, atom->x, j, CSPHLayout::GRADIENT, active, nullptr);
  double *values = partners.values(j);
  MapRow history(values + rows.form_state());
  history = f * history;
  if (pair.material(atom->type[j]).plastic())
    CSPH::push_forward_plastic(f, values + rows.plastic_values());
  old.ids.assign(partners.ids(j), partners.ids(j) + row.n);
  old.index.assign(row.index, row.index + row.n);
  old.rest.resize(row.n);
  old.offsets.resize(row.n);
  old.weights.resize(row.n);
  const int at = rows.form_weights();
  for (int k = 0; k < row.n; k++) {
    const Vec3 R(row.weight(k, at), row.weight(k, at + 1), row.weight(k, at + 2));
    old.rest[k] = f * R;
    old.weights[k] = row.weight(k, at + 3);
    old.offsets[k] = active.project(Vec3::Map(atom->x[row.index[k]]) - Vec3::Map(atom->x[j]));
  }
  return f;
}

/* ----------------------------------------------------------------------
   partners that stay keep their weight and pushed rest offset, new ones
   start at rest with their kernel weight; past `reweight` every weight is
   renewed from the rest offsets, and the stretch starts again
------------------------------------------------------------------------- */

void CSPHULConvected::convect_row(int j, const CSPHFound &found, Mat3 &stretch)
{
  const double support = pair.support(atom->type[j]);
  const CSPH::Kernel at = pair.kernel_function().at_support(support);
  rest.resize(found.n);
  offsets.resize(found.n);
  weights.resize(found.n);
  partners_scratch.assign(found.index, found.index + found.n);
  size_t o = 0;
  for (int k = 0; k < found.n; k++) {
    const tagint id = atom->tag[found.index[k]];
    while (o < old.ids.size() && old.ids[o] < id) o++;
    offsets[k] = found.fit_offsets[k];
    if (o < old.ids.size() && old.ids[o] == id) {
      rest[k] = old.rest[o];
      weights[k] = old.weights[o];
    } else {
      rest[k] = offsets[k];
      weights[k] =
          CSPH::kernel_weight(at, support, found.distances[k], atom->vfrac[found.index[k]]);
    }
  }
  if (reweight > 0.0 && !CSPH::log_stretch_exceeds(stretch, reweight)) return;
  for (int k = 0; k < found.n; k++)
    weights[k] = CSPH::kernel_weight(at, support, rest[k].norm(), atom->vfrac[found.index[k]]);
  stretch.setIdentity();
  renewed++;
}

/* ---------------------------------------------------------------------- */

void CSPHULConvected::extra_weights(int, const CSPHBuiltRow &built, double *row)
{
  const int capacity = pair.stencil().capacity(), at = pair.stencil().layout().form_weights();
  for (int k = 0; k < built.n; k++) {
    for (int d = 0; d < 3; d++) row[(at + d) * capacity + k] = built.fit_offsets[k][d];
    row[(at + 3) * capacity + k] = built.scalar_weights[k];
  }
}

/* ---------------------------------------------------------------------- */

void CSPHULConvected::keep_row()
{
  rest = old.rest;
  offsets = old.offsets;
  weights = old.weights;
  partners_scratch = old.index;
}

/* ----------------------------------------------------------------------
   the row of owned atom j from rest, offsets and weights, with the affine
   part of the fit absorbed; returns the reciprocal condition of the fit,
   and writes nothing below RCOND_WARN unless the row is required (a kept
   row: then only a singular fit is an error)
------------------------------------------------------------------------- */

double CSPHULConvected::write_row(int j, const Mat3 &stretch, bool required)
{
  const int n = int(partners_scratch.size());
  gradients.resize(n);
  Mat3 absorbed;
  const CSPH::GradientFit fit = CSPH::absorb_affine_part(active, n, offsets.data(), weights.data(),
                                                         rest.data(), gradients.data(), absorbed);
  if (!required && fit.rcond < CSPHStencil::RCOND_WARN) return fit.rcond;
  CSPHStencil &stencil = pair.stencil();
  stencil.check_condition(j, fit.rcond, n, pair.command());
  const CSPHLayout &rows = stencil.layout();
  double *row = stencil.start_row(j, n, partners_scratch.data());
  const int capacity = stencil.capacity(), at = rows.form_weights();
  for (int k = 0; k < n; k++) {
    for (int d = 0; d < 3; d++) {
      row[(CSPHLayout::GRADIENT + d) * capacity + k] = gradients[k][d];
      row[(at + d) * capacity + k] = rest[k][d];
    }
    row[(at + 3) * capacity + k] = weights[k];
  }
  stencil.write_hourglass(j, row, atom->vfrac[j], fit.moment, n, weights.data());
  MapRow(stencil.values(j) + rows.form_state() + 9) = absorbed * stretch;
  return fit.rcond;
}

/* ---------------------------------------------------------------------- */

double CSPHULConvected::memory_usage() const
{
  return double(rest.capacity() + offsets.capacity() + gradients.capacity()) * sizeof(Vec3);
}
