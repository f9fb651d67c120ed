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

#include <cmath>

using namespace LAMMPS_NS;
using CSPH::ConstMapRow;
using CSPH::MapRow;
using CSPH::Mat3;
using CSPH::Vec3;

// the log-stretch of a stencil since its weights were renewed past which they are renewed
static constexpr double DEFAULT_REWEIGHT = 0.5;
// the plastic strain over which a flowing particle forgets the residuals of its partners
static constexpr double DEFAULT_MEMORY = 0.05;
// a new row replaces the old one only when its fit is this well conditioned and the affine part
// it absorbs this small (Frobenius norm of A - I): a stencil squashed against a wall, or nearly
// flat, would otherwise turn the rest offsets with an ill-determined A
static constexpr double RCOND_ACCEPT = 1.0e-2;
static constexpr double ABSORB_ACCEPT = 0.1;
// a partner leaves a row only when it is this fraction of the support beyond it
static constexpr double LEAVE_MARGIN = 0.2;

/* ---------------------------------------------------------------------- */

CSPHULConvected::CSPHULConvected(LAMMPS *lmp, PairCSPH &owner, const CSPH::ActiveDims &active_) :
    CSPHULForm(lmp, owner), active(active_), reweight(DEFAULT_REWEIGHT), memory(DEFAULT_MEMORY),
    renewed(0), added(0), dropped(0), rebuilding(false)
{
}

bool CSPHULConvected::parse(const std::string &key, const std::string &value, int iarg)
{
  if (key == "reweight")
    reweight = nonnegative(key, value, iarg);
  else if (key == "memory")
    memory = value == "none" ? 0.0 : nonnegative(key, value, iarg, true);
  else
    return false;
  return true;
}

/* ----------------------------------------------------------------------
   the yield limit of the hourglass energy already frees a flowing particle
   from its hourglass energy, so it replaces the plastic memory: with both,
   nothing holds the non-affine modes of a flow (Taylor bar at 0.81 mm,
   hourglass/yield 0.03 memory 0.05: final length 17.6 mm, -19 %)
------------------------------------------------------------------------- */

void CSPHULConvected::finish_settings()
{
  if (pair.hourglass_yield_ratio() == 0.0) return;
  if (pair.given("memory") && memory > 0.0)
    error->all(FLERR,
               "{}: memory {} with hourglass/yield {}: the yield limit replaces the plastic "
               "memory, and with both nothing holds the non-affine modes of a flow; use "
               "memory none (the default with hourglass/yield) or hourglass/yield none",
               pair.command(), memory, pair.hourglass_yield_ratio());
  memory = 0.0;
}

std::string CSPHULConvected::settings_text() const
{
  return fmt::format("reweight {} memory {}", reweight,
                     memory > 0.0 ? fmt::format("{}", memory) : "none");
}

void CSPHULConvected::write_settings(FILE *fp) const
{
  const double values[2] = {reweight, memory};
  fwrite(values, sizeof(double), 2, fp);
}

void CSPHULConvected::read_settings(FILE *fp)
{
  double values[2];
  read_values(fp, values, 2);
  reweight = values[0];
  memory = values[1];
}

/* ----------------------------------------------------------------------
   per particle F_r (9), the stretch Q of its stencil since its weights were
   renewed (9), its plastic strain at the last rebuild (1) and its
   hourglass coefficient (1); per partner the rest offset (3) and the
   weight (1)
------------------------------------------------------------------------- */

void CSPHULConvected::declare(CSPHLayout &rows) const
{
  rows.form_planes = 4;
  rows.form_values = 20;
}

void CSPHULConvected::begin_reference()
{
  CSPHStencil &partners = pair.stencil();
  const int at = partners.layout().form_state();
  for (int i = 0; i < atom->nlocal; i++) {
    MapRow(partners.values(i) + at).setIdentity();
    MapRow(partners.values(i) + at + 9).setIdentity();
    partners.values(i)[at + 18] = 0.0;
    partners.values(i)[at + 19] = 0.0;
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
  renewed = added = dropped = 0;
  CSPHStencil::Source current;
  current.search = current.fit = atom->x;
  current.volumes = atom->vfrac;
  current.list = candidates();
  current.rule = this;
  Rebuilt counts;
  rebuilding = true;
  // send buffers not const: the MPI stubs of LAMMPS's serial builds declare them void *
  bigint local = pair.stencil().build(current, pair.command());
  rebuilding = false;
  MPI_Allreduce(&local, &counts.kept, 1, MPI_LMP_BIGINT, MPI_SUM, world);
  bigint mine[3] = {renewed, added, dropped};
  bigint all[3] = {0, 0, 0};
  MPI_Allreduce(mine, all, 3, MPI_LMP_BIGINT, MPI_SUM, world);
  counts.renewed = all[0];
  counts.added = all[1];
  counts.dropped = all[2];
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
  const bool renew = convect_row(j, found, stretch);
  const double rcond = write_row(j, stretch, false, renew);
  if (rcond > 0.0) return rcond;
  stored = false;
  keep_row();
  return write_row(j, pushed, true, false);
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
  old.hourglass_energy = 0.0;
  for (int k = 0; k < row.n; k++) {
    const Vec3 R(row.weight(k, at), row.weight(k, at + 1), row.weight(k, at + 2));
    old.rest[k] = f * R;
    old.weights[k] = row.weight(k, at + 3);
    old.offsets[k] = active.project(Vec3::Map(atom->x[row.index[k]]) - Vec3::Map(atom->x[j]));
    if (rows.hourglass)
      old.hourglass_energy += 0.5 * row.weight(k, rows.hourglass_weight()) *
          (old.offsets[k] - old.rest[k]).squaredNorm();
  }
  return f;
}

/* ----------------------------------------------------------------------
   partners that stay keep their weight and pushed rest offset, new ones
   start at rest with their kernel weight; past `reweight` every weight is
   renewed from the rest offsets, and the stretch starts again
------------------------------------------------------------------------- */

bool CSPHULConvected::convect_row(int j, const CSPHFound &found, Mat3 &stretch)
{
  const double support = pair.support(atom->type[j]);
  const CSPH::Kernel at = pair.kernel_function().at_support(support);
  rest.clear();
  offsets.clear();
  weights.clear();
  partners_scratch.clear();
  size_t o = 0;
  bigint kept = 0;
  for (int k = 0; k < found.n; k++) {
    const tagint id = atom->tag[found.index[k]];
    while (o < old.ids.size() && old.ids[o] < id) o++;
    const bool stays = o < old.ids.size() && old.ids[o] == id;
    partners_scratch.push_back(found.index[k]);
    offsets.push_back(found.fit_offsets[k]);
    rest.push_back(stays ? old.rest[o] : found.fit_offsets[k]);
    weights.push_back(
        stays ? old.weights[o]
              : CSPH::kernel_weight(at, support, found.distances[k], atom->vfrac[found.index[k]]));
    kept += stays;
  }
  added += bigint(partners_scratch.size()) - kept;
  dropped += bigint(old.ids.size()) - kept;
  if (reweight > 0.0 && !CSPH::log_stretch_exceeds(stretch, reweight)) return false;
  rest_kernel_weights(j, weights);
  stretch.setIdentity();
  renewed++;
  return true;
}

/* ----------------------------------------------------------------------
   a rebuild searches beyond the support, so that partners stay until they
   are LEAVE_MARGIN beyond it
------------------------------------------------------------------------- */

double CSPHULConvected::support(int, double type_support) const
{
  return rebuilding ? (1.0 + LEAVE_MARGIN) * type_support : type_support;
}

double CSPHULConvected::list_margin() const
{
  return LEAVE_MARGIN * pair.largest_support();
}

/* ---------------------------------------------------------------------- */

void CSPHULConvected::extra_weights(int j, const CSPHBuiltRow &built, double *row)
{
  CSPHStencil &stencil = pair.stencil();
  const int capacity = stencil.capacity(), at = stencil.layout().form_weights();
  for (int k = 0; k < built.n; k++) {
    for (int d = 0; d < 3; d++) row[(at + d) * capacity + k] = built.fit_offsets[k][d];
    row[(at + 3) * capacity + k] = built.scalar_weights[k];
  }
  stencil.values(j)[stencil.layout().form_state() + 19] = built.hourglass_coefficient;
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
   part of the fit absorbed; returns the reciprocal condition of the fit. A
   new row that is not accepted is not written (returns 0); a required one
   (the old row, kept) is, and only a singular fit is an error
------------------------------------------------------------------------- */

double CSPHULConvected::write_row(int j, const Mat3 &stretch, bool required, bool renew)
{
  const int n = int(partners_scratch.size());
  gradients.resize(n);
  Mat3 absorbed;
  CSPH::GradientFit fit = CSPH::absorb_affine_part(active, n, offsets.data(), weights.data(),
                                                   rest.data(), gradients.data(), absorbed);
  const bool accepted =
      fit.rcond >= RCOND_ACCEPT && (absorbed - Mat3::Identity()).norm() <= ABSORB_ACCEPT;
  if (!required && !accepted) return 0.0;
  CSPHStencil &stencil = pair.stencil();
  const CSPHLayout &rows = stencil.layout();
  double coefficient = stencil.values(j)[rows.form_state() + 19];
  if (renew && rows.hourglass) coefficient = renewed_coefficient(j, fit);
  Mat3 absorbed_all = absorbed;
  const double released = forget(j, coefficient, fit, absorbed_all);
  stencil.check_condition(j, fit.rcond, n, pair.command());
  // start_row may move the store: the values of j are taken after it
  double *row = stencil.start_row(j, n, partners_scratch.data());
  double *values = stencil.values(j);
  values[rows.form_state() + 19] = coefficient;
  const int capacity = stencil.capacity(), at = rows.form_weights();
  for (int k = 0; k < n; k++) {
    for (int d = 0; d < 3; d++) {
      row[(CSPHLayout::GRADIENT + d) * capacity + k] = gradients[k][d];
      row[(at + d) * capacity + k] = rest[k][d];
    }
    row[(at + 3) * capacity + k] = weights[k];
  }
  stencil.write_scaled_hourglass(j, row, coefficient, fit.moment, n, weights.data());
  MapRow(values + rows.form_state() + 9) = absorbed_all * stretch;
  if (pair.material(atom->type[j]).plastic()) {
    double *plastic = values + rows.plastic_values();
    plastic[10] += released;
    values[rows.form_state() + 18] = CSPH::plastic_strain(plastic);
  }
  return fit.rcond;
}

/* ----------------------------------------------------------------------
   the hourglass coefficient of a row whose weights are renewed: that of
   csph_hourglass.h for the new stencil, scaled so that the row keeps its
   hourglass energy (the particles sit near the equilibrium of the old
   weights, and the new ones would otherwise find them above it, measured on
   the twisting column), within a factor of 2 of it
------------------------------------------------------------------------- */

double CSPHULConvected::renewed_coefficient(int j, const CSPH::GradientFit &fit) const
{
  const double geometric = CSPH::hourglass_coefficient(pair.hourglass_stiffness(j), atom->vfrac[j],
                                                       fit.moment, active.count());
  const double squares =
      CSPH::residual_squares(int(rest.size()), offsets.data(), weights.data(), rest.data());
  if (!(squares > 0.0) || !(old.hourglass_energy > 0.0)) return geometric;
  const double kept = 2.0 * old.hourglass_energy / squares;
  return std::min(2.0 * geometric, std::max(0.5 * geometric, kept));
}

/* ----------------------------------------------------------------------
   the kernel weights of the lengths of the rest offsets of the row being
   written, for owned atom j
------------------------------------------------------------------------- */

void CSPHULConvected::rest_kernel_weights(int j, std::vector<double> &out) const
{
  const double support = pair.support(atom->type[j]);
  const CSPH::Kernel at = pair.kernel_function().at_support(support);
  out.resize(rest.size());
  for (size_t k = 0; k < rest.size(); k++)
    out[k] = CSPH::kernel_weight(at, support, rest[k].norm(), atom->vfrac[partners_scratch[k]]);
}

/* ----------------------------------------------------------------------
   a plastic particle that flowed by de_p since its last rebuild keeps the
   fraction keep = exp(-de_p / memory) of its residuals, and of its partners'
   weights and its hourglass coefficient the fraction keep, the rest renewed
   from the kernel (csph_convected.h); returns the hourglass energy released
   (counted as plastic work)
------------------------------------------------------------------------- */

double CSPHULConvected::forget(int j, double &coefficient, CSPH::GradientFit &fit, Mat3 &absorbed)
{
  if (memory <= 0.0 || !pair.material(atom->type[j]).plastic()) return 0.0;
  const CSPHLayout &rows = pair.stencil().layout();
  const double *values = pair.stencil().values(j);
  const double flowed =
      CSPH::plastic_strain(values + rows.plastic_values()) - values[rows.form_state() + 18];
  if (!(flowed > 0.0)) return 0.0;
  const int n = int(partners_scratch.size());
  const double keep = std::exp(-flowed / memory);
  const double before =
      0.5 * coefficient * CSPH::residual_squares(n, offsets.data(), weights.data(), rest.data());
  rest_kernel_weights(j, renewed_weights);
  weight_scratch.resize(n);
  CSPH::forget_weights(active, n, rest.data(), renewed_weights.data(), keep, RCOND_ACCEPT,
                       weights.data(), weight_scratch.data(), gradients.data());
  const double after_squares =
      CSPH::forget_residuals(active, n, offsets.data(), weights.data(), keep, rest.data(),
                             gradients.data(), fit, absorbed)
          .second;
  if (rows.hourglass)
    coefficient = keep * coefficient +
        (1.0 - keep) *
            CSPH::hourglass_coefficient(pair.hourglass_stiffness(j), atom->vfrac[j], fit.moment,
                                        active.count());
  return before - 0.5 * coefficient * after_squares;
}

/* ---------------------------------------------------------------------- */

double CSPHULConvected::memory_usage() const
{
  return double(rest.capacity() + offsets.capacity() + gradients.capacity()) * sizeof(Vec3);
}
