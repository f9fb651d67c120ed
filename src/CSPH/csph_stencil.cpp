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

#include "csph_stencil.h"

#include "atom.h"
#include "comm.h"
#include "csph_cell_list.h"
#include "csph_hourglass.h"
#include "csph_minimum_image.h"
#include "domain.h"
#include "error.h"
#include "fix_csph_partners.h"
#include "neigh_list.h"
#include "update.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <memory>

using namespace LAMMPS_NS;
using CSPH::Mat3;
using CSPH::Vec3;

// partners closer to the support radius than this fraction of it are left out
static constexpr double SUPPORT_TIE = 1.0e-10;

/* ---------------------------------------------------------------------- */

CSPHStencil::CSPHStencil(LAMMPS *lmp, FixCSPHPartners *partners, const CSPH::Kernel &kernel_,
                         const CSPH::ActiveDims &active_, const CSPHStencilClient &client_) :
    Pointers(lmp),
    store(partners), kernel(kernel_), active(active_), client(client_)
{
}

/* ---------------------------------------------------------------------- */

void CSPHStencil::set_layout(const CSPHLayout &layout)
{
  rows = layout;
  store->configure(rows.per_partner(), rows.per_atom());
}

/* ---------------------------------------------------------------------- */

CSPHStencil::Row CSPHStencil::row(int j) const
{
  return {store->count(j), index.data() + offset[j], store->weights(j), store->capacity()};
}

int CSPHStencil::count(int j) const
{
  return store->count(j);
}

int CSPHStencil::capacity() const
{
  return store->capacity();
}

const tagint *CSPHStencil::ids(int j) const
{
  return store->ids(j);
}

const double *CSPHStencil::values(int j) const
{
  return store->values(j);
}

double *CSPHStencil::values(int j)
{
  return store->values(j);
}

/* ----------------------------------------------------------------------
   partners of owned atom j among `candidates`: other members whose kernel
   offset (metric times fit offset, projected onto the active directions)
   lies within its support, in ascending ID order so that every sum is
   independent of how atoms are spread over processes
------------------------------------------------------------------------- */

void CSPHStencil::gather(int j, const Source &source, const std::string &command)
{
  const tagint *tag = atom->tag;
  const double support = support_of(j, source);
  const double reach = support * (1.0 - SUPPORT_TIE);
  const bool held_directions = active.count() < 3;
  const Mat3 metric = source.metric ? Mat3(Eigen::Map<const CSPH::RowMajor3>(source.metric[j]))
                                    : Mat3::Identity();
  const Vec3 search_j = Vec3::Map(source.search[j]);
  // a candidate whose squared distance is clearly beyond the reach is dropped without its root;
  // the root decides the others
  const double clearly_beyond = reach * reach * (1.0 + 1.0e-12);
  const auto outside = [&](const Vec3 &offset, double &distance) {
    const double squared = offset.squaredNorm();
    if (squared > clearly_beyond) return true;
    distance = std::sqrt(squared);
    return distance >= reach;
  };
  inside.clear();
  double distance = 0.0;
  const bool restricted = client.restricts_partners();
  const double join = source.rule ? source.rule->join_support(j, client.support(j)) : support;
  mark_stored_row(j, true);
  for (const int k : candidates) {
    if (tag[k] == tag[j] || !is_member[k]) continue;
    const bool stored = stored_slot[k] >= 0;
    // the client's restrictions keep new partners out, never drop one the row has
    if (restricted && !stored && !client.bonded(j, k)) continue;
    // with a metric, partners must also lie within the support in the search positions, so
    // that any candidate list reaching the support finds the same partners; the cheaper test
    // comes first
    if (source.metric && outside(active.project(Vec3::Map(source.search[k]) - search_j), distance))
      continue;
    double delta[3];
    for (int d = 0; d < 3; d++) delta[d] = source.fit[k][d] - source.fit[j][d];
    if (source.minimum_image) CSPH::minimum_image(domain, delta);
    const Vec3 offset(delta[0], delta[1], delta[2]);
    const Vec3 fit = active.project(offset);
    // lattice neighbours exactly at the support radius carry no kernel weight but would enter
    // the unweighted moment of the Hessian correction depending on round-off: leave them out
    if (outside(source.metric ? Vec3(active.project(metric * fit)) : fit, distance)) continue;
    if (!stored && distance >= join) continue;
    if (held_directions && (offset - fit).norm() > 1.0e-8 * support)
      error->one(FLERR,
                 "{}: atoms {} and {} are offset by {} in a held direction: with the "
                 "active keyword the body must be a single line or layer of particles",
                 command, tag[j], tag[k], (offset - fit).norm());
    inside.push_back({tag[k], k, fit, distance});
  }
  keep_sorted_inside(j);
  mark_stored_row(j, false);
}

/* ----------------------------------------------------------------------
   partners and weights of all owned members in the source configuration,
   one atom at a time: its candidates (neighbor list row or the bins over
   the search positions), its partners among them, then its row of weights
------------------------------------------------------------------------- */

int CSPHStencil::build(const Source &source, const std::string &command)
{
  is_member.resize(atom->nlocal + atom->nghost);
  for (size_t i = 0; i < is_member.size(); i++) is_member[i] = client.member(int(i));
  stored_slot.assign(is_member.size(), -1);
  std::vector<std::array<double, 3>> points;
  const std::unique_ptr<CSPH::CellList> cells = source.list ? nullptr : bin_search(source, points);
  double worst = 1.0;
  tagint worst_atom = 0;
  int poor = 0, kept = 0;
  for (int j = 0; j < atom->nlocal; j++) {
    if (source.only && !source.only[j]) continue;
    if (!is_member[j]) {
      store->set_partners(j, 0, nullptr);
      continue;
    }
    if (source.list) {
      const int *neighbors = source.list->firstneigh[j];
      candidates.resize(source.list->numneigh[j]);
      for (int c = 0; c < source.list->numneigh[j]; c++) candidates[c] = neighbors[c] & NEIGHMASK;
    } else {
      cells->near(points[j], candidates);
    }
    gather(j, source, command);
    bool stored = true;
    const double rcond = store_row(j, source, command, source.only != nullptr, stored);
    if (!stored) {
      if (source.only) source.only[j] = 0;
      kept++;
      continue;
    }
    if (rcond >= RCOND_WARN) continue;
    poor++;
    if (rcond < worst) {
      worst = rcond;
      worst_atom = atom->tag[j];
    }
  }
  // every process must be able to receive the largest row of any other
  int mymax = store->capacity(), maxpartner = 0;
  MPI_Allreduce(&mymax, &maxpartner, 1, MPI_INT, MPI_MAX, world);
  store->reserve(maxpartner);
  warn_ill_conditioned(poor, worst, worst_atom, command);
  store->mark_built();
  return kept;
}

/* ----------------------------------------------------------------------
   bins of the largest support over the search positions of owned and ghost
   atoms, for a build without a neighbor list (after is_member is set)
------------------------------------------------------------------------- */

std::unique_ptr<CSPH::CellList> CSPHStencil::bin_search(const Source &source,
                                                        std::vector<std::array<double, 3>> &points)
{
  points.resize(atom->nlocal + atom->nghost);
  for (size_t i = 0; i < points.size(); i++)
    for (int d = 0; d < 3; d++) points[i][d] = source.search[i][d];
  const bool periodic[3] = {domain->xperiodic != 0, domain->yperiodic != 0, domain->zperiodic != 0};
  double bin = 0.0;
  for (int j = 0; j < atom->nlocal; j++)
    if (is_member[j]) bin = std::max(bin, support_of(j, source));
  return std::make_unique<CSPH::CellList>(points, bin > 0.0 ? bin : 1.0, periodic, domain->boxlo,
                                          domain->boxhi);
}

/* ---------------------------------------------------------------------- */

double CSPHStencil::support_of(int j, const Source &source) const
{
  const double support = client.support(j);
  return source.rule ? source.rule->support(j, support) : support;
}

/* ----------------------------------------------------------------------
   weights of owned atom j from the partners just found; returns the
   reciprocal condition number of its correction matrix
------------------------------------------------------------------------- */

double CSPHStencil::store_row(int j, const Source &source, const std::string &command,
                              bool keep_poor, bool &stored)
{
  if (found.index.empty())
    error->one(FLERR, "{}: atom {} has no partners within its support radius {}", command,
               atom->tag[j], support_of(j, source));
  if (!source.rule || !source.rule->fits_rows())
    return kernel_fit(j, source, command, keep_poor, stored);
  const CSPHFound partners{int(found.index.size()), found.index.data(), found.fit.data(),
                           found.distance.data()};
  return source.rule->fit(j, partners, keep_poor, stored);
}

/* ----------------------------------------------------------------------
   the kernel weights of csph_correction.h, the hourglass weights and the
   rule's own weights
------------------------------------------------------------------------- */

double CSPHStencil::kernel_fit(int j, const Source &source, const std::string &command,
                               bool keep_poor, bool &stored)
{
  const int n = int(found.index.size());
  const double support = support_of(j, source);
  const int *partners = found.index.data();
  volume_scratch.resize(n);
  weight_scratch.resize(n);
  gradient_scratch.resize(n);
  for (int k = 0; k < n; k++) volume_scratch[k] = source.volumes[partners[k]];
  const CSPH::GradientFit fit = CSPH::least_squares_gradient(
      kernel, support, active, n, found.distance.data(), found.fit.data(), volume_scratch.data(),
      gradient_scratch.data(), weight_scratch.data());
  stored = !(keep_poor && fit.rcond < RCOND_WARN);
  if (!stored) return fit.rcond;
  check_condition(j, fit.rcond, n, command);
  double *row = start_row(j, n, partners);
  const int capacity = store->capacity();
  for (int k = 0; k < n; k++)
    for (int d = 0; d < 3; d++)
      row[(CSPHLayout::GRADIENT + d) * capacity + k] = gradient_scratch[k][d];
  const double coefficient =
      write_hourglass(j, row, source.volumes[j], fit.moment, n, weight_scratch.data());
  if (source.rule) {
    const CSPHBuiltRow built{n,
                             partners,
                             found.fit.data(),
                             found.distance.data(),
                             volume_scratch.data(),
                             gradient_scratch.data(),
                             weight_scratch.data(),
                             coefficient,
                             support,
                             &command};
    source.rule->extra_weights(j, built, row);
  }
  return fit.rcond;
}

/* ---------------------------------------------------------------------- */

void CSPHStencil::check_condition(int j, double rcond, int n, const std::string &command) const
{
  if (rcond >= RCOND_MIN) return;
  error->one(FLERR,
             "{}: gradient correction matrix of atom {} is singular (reciprocal "
             "condition {:.3g}) with {} partners within support {}: the partners are too few "
             "or lie on a line or plane; increase the support radius, or use the active "
             "keyword for a 1-D or 2-D body",
             command, atom->tag[j], rcond, n, client.support(j));
}

/* ---------------------------------------------------------------------- */

double *CSPHStencil::start_row(int j, int n, const int *partners)
{
  store->reserve(n);
  id_scratch.resize(n);
  for (int k = 0; k < n; k++) id_scratch[k] = atom->tag[partners[k]];
  return store->set_partners(j, n, id_scratch.data());
}

/* ---------------------------------------------------------------------- */

double CSPHStencil::write_hourglass(int j, double *row, double volume, const Mat3 &moment, int n,
                                    const double *scalar_weights)
{
  if (!rows.hourglass) return 0.0;
  const double c =
      CSPH::hourglass_coefficient(client.hourglass_stiffness(j), volume, moment, active.count());
  write_scaled_hourglass(j, row, c, moment, n, scalar_weights);
  return c;
}

void CSPHStencil::write_scaled_hourglass(int j, double *row, double coefficient, const Mat3 &moment,
                                         int n, const double *scalar_weights)
{
  if (!rows.hourglass) return;
  const int capacity = store->capacity();
  for (int k = 0; k < n; k++)
    row[rows.hourglass_weight() * capacity + k] = coefficient * scalar_weights[k];
  Eigen::Map<CSPH::RowMajor3>(store->values(j) + CSPHLayout::SCALED_MOMENT) = coefficient * moment;
}

/* ----------------------------------------------------------------------
   one warning for all processes: how many particles, and the worst one
------------------------------------------------------------------------- */

void CSPHStencil::warn_ill_conditioned(int poor, double worst, tagint worst_atom,
                                       const std::string &command) const
{
  int total = 0;
  double global_worst = 1.0;
  MPI_Allreduce(&poor, &total, 1, MPI_INT, MPI_SUM, world);
  MPI_Allreduce(&worst, &global_worst, 1, MPI_DOUBLE, MPI_MIN, world);
  tagint mine = worst == global_worst ? worst_atom : 0, atom_id = 0;
  MPI_Allreduce(&mine, &atom_id, 1, MPI_LMP_TAGINT, MPI_MAX, world);
  if (total > 0 && comm->me == 0)
    error->warning(FLERR,
                   "{}: {} particles have an ill-conditioned gradient correction (worst: atom "
                   "{}, reciprocal condition {:.3g}): their gradients amplify round-off; check "
                   "the particle layout or increase the support radius",
                   command, total, atom_id, global_worst);
}

/* ----------------------------------------------------------------------
   map partner IDs to local indices; needed after every reneighboring
------------------------------------------------------------------------- */

void CSPHStencil::refresh_indices(const std::string &command)
{
  const int nlocal = atom->nlocal;
  offset.resize(nlocal + 1);
  offset[0] = 0;
  for (int j = 0; j < nlocal; j++) offset[j + 1] = offset[j] + store->count(j);
  index.resize(offset[nlocal]);
  for (int j = 0; j < nlocal; j++) {
    const int n = store->count(j);
    if (n == 0 && client.member(j))
      error->one(FLERR,
                 "{}: atom {} has no reference partners: atoms created after the first "
                 "run are not part of the reference configuration",
                 command, atom->tag[j]);
    const tagint *ids = store->ids(j);
    for (int k = 0; k < n; k++) {
      const int m = atom->map(ids[k]);
      if (m < 0)
        error->one(FLERR,
                   "{}: partner {} of atom {} is missing at step {}: it was deleted, or the "
                   "body deformed beyond the ghost cutoff {}; raise it with comm_modify cutoff",
                   command, ids[k], atom->tag[j], update->ntimestep, comm->get_comm_cutoff());
      // most partners have no other image here: the position test is for those that do
      index[offset[j] + k] = atom->sametag[m] < 0 ? m : domain->closest_image(j, m);
    }
  }
}

/* ---------------------------------------------------------------------- */

double CSPHStencil::memory_usage() const
{
  return double(index.capacity() + offset.capacity()) * sizeof(int);
}
