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

// The reference updates of pair style csph/ulsph, their communication and restart settings.

#include "pair_csph_ulsph.h"

#include "atom.h"
#include "comm.h"
#include "csph_eta_stabilisation.h"
#include "csph_linalg.h"
#include "csph_stencil.h"
#include "error.h"
#include "memory.h"
#include "neighbor.h"
#include "update.h"

using namespace LAMMPS_NS;
using CSPH::Mat3;
using MapRow = Eigen::Map<CSPH::RowMajor3>;
using ConstMapRow = Eigen::Map<const CSPH::RowMajor3>;

/* ---------------------------------------------------------------------- */

void PairCSPHULSPH::grow_update_state()
{
  if (atom->nmax <= nmax_update) return;
  nmax_update = atom->nmax;
  memory->grow(volume_at_update, nmax_update, "pair:volume_at_update");
  memory->grow(metric, nmax_update, 9, "pair:metric");
  memory->grow(rebuild, nmax_update, "pair:rebuild");
}

/* ----------------------------------------------------------------------
   the paper's update: F_r <- f F_r with the old operator, then partners and
   weights rebuilt in the current configuration with the current volumes:
   f = I afterwards
------------------------------------------------------------------------- */

void PairCSPHULSPH::update_incremental()
{
  const CSPHLayout &rows = partners->layout();
  if (rows.eta) {
    comm_stage = COMM_ETA;
    eta_form->standard_gradients(this, *partners);
  }
  for (int j = 0; j < atom->nlocal; j++) {
    if (partners->count(j) == 0) continue;
    MapRow history(partners->values(j) + rows.history_values());
    double f[9];
    current_gradient(j, f);
    const Mat3 F = Mat3(ConstMapRow(f)) * history;
    const double J = F.determinant();
    if (!(J > 0.0))
      error->one(FLERR,
                 "{}: atom {} is inverted or undefined (J = {}) at the reference update "
                 "of step {}",
                 command(), atom->tag[j], J, update->ntimestep);
    history = F;
    volume_at_update[j] = J * atom->vfrac[j];
  }
  comm_stage = COMM_VOLUME;
  comm->forward_comm(this, 1);
  const bool use_list = !scale_support;
  if (use_list && occasional_list()) neighbor->build_one(list);
  CSPHStencil::Source current;
  current.search = current.fit = atom->x;
  current.volumes = volume_at_update;
  current.list = use_list ? list : nullptr;
  partners->build(current, command());
  rebuilt_this_run += atom->natoms;
  rebuilt_total += atom->natoms;
}

/* ----------------------------------------------------------------------
   the direct update: the rows of the particles whose stencil has strained
   past `distortion` since their last rebuild are rebuilt among the current
   neighbours, with kernel distances |m X_jk| in the smoothed metric m of
   their deformation and F still fitted to the initial offsets X_jk
------------------------------------------------------------------------- */

void PairCSPHULSPH::update_direct()
{
  // the deformation gradients of the last force evaluation, one step old, stored with the
  // particles (so the same on any number of processes and in a run continued from a restart
  // file, whose setup evaluates them at the positions of that step)
  const int last = partners->layout().last_gradient_values();
  for (int j = 0; j < atom->nlocal; j++)
    if (partners->count(j) > 0)
      for (int c = 0; c < 9; c++) defgrad[j][c] = partners->values(j)[last + c];
  const int mine = mark_distorted();
  bigint local = mine, total = 0;
  MPI_Allreduce(&local, &total, 1, MPI_LMP_BIGINT, MPI_SUM, world);
  if (total == 0) return;
  comm_stage = COMM_DEFGRAD;
  comm->forward_comm(this, 9);
  smoothed_metrics();
  if (occasional_list()) neighbor->build_one(list);
  CSPHStencil::Source current;
  current.search = atom->x;
  current.fit = atom->x0;
  current.minimum_image = true;
  current.volumes = atom->vfrac;
  current.metric = metric;
  current.list = list;
  current.only = rebuild;
  local = partners->build(current, command());
  bigint kept = 0;
  MPI_Allreduce(&local, &kept, 1, MPI_LMP_BIGINT, MPI_SUM, world);
  const int at = partners->layout().metric_values();
  for (int j = 0; j < atom->nlocal; j++)
    if (rebuild[j]) MapRow(partners->values(j) + at) = ConstMapRow(metric[j]).inverse();
  rebuilt_this_run += total - kept;
  rebuilt_total += total - kept;
  kept_this_run += kept;
}

/* ----------------------------------------------------------------------
   marks the members whose largest principal log-stretch since their last
   rebuild, max |ln lambda| of A = F m^-1, exceeds `distortion`
------------------------------------------------------------------------- */

int PairCSPHULSPH::mark_distorted()
{
  const int at = partners->layout().metric_values();
  int count = 0;
  for (int j = 0; j < atom->nlocal; j++) {
    rebuild[j] = 0;
    if (partners->count(j) == 0) continue;
    const Mat3 A = ConstMapRow(defgrad[j]) * ConstMapRow(partners->values(j) + at);
    if (distortion == 0.0 || CSPH::log_stretch_exceeds(A, distortion)) {
      rebuild[j] = 1;
      count++;
    }
  }
  return count;
}

/* ----------------------------------------------------------------------
   m_j = (F_j + mean of F_k over its partners) / 2: the metric follows the
   particle-scale average of the deformation, not the content of F at the
   lattice scale, which would otherwise feed back through the updates
------------------------------------------------------------------------- */

void PairCSPHULSPH::smoothed_metrics()
{
  for (int j = 0; j < atom->nlocal; j++) {
    if (!rebuild[j]) continue;
    const CSPHStencil::Row row = partners->row(j);
    Mat3 mean = Mat3::Zero();
    for (int k = 0; k < row.n; k++) mean += ConstMapRow(defgrad[row.index[k]]);
    MapRow{metric[j]} = 0.5 * (ConstMapRow(defgrad[j]) + mean / row.n);
  }
}

/* ---------------------------------------------------------------------- */

int PairCSPHULSPH::pack_forward_comm(int n, int *list, double *buf, int /*pbc_flag*/, int * /*pbc*/)
{
  if (comm_stage == COMM_ETA) return eta_form->pack_forward_comm(n, list, buf);
  int m = 0;
  for (int i = 0; i < n; i++) {
    if (comm_stage == COMM_VOLUME)
      buf[m++] = volume_at_update[list[i]];
    else
      for (int c = 0; c < 9; c++) buf[m++] = defgrad[list[i]][c];
  }
  return m;
}

/* ---------------------------------------------------------------------- */

void PairCSPHULSPH::unpack_forward_comm(int n, int first, double *buf)
{
  if (comm_stage == COMM_ETA) return eta_form->unpack_forward_comm(n, first, buf);
  int m = 0;
  for (int i = first; i < first + n; i++) {
    if (comm_stage == COMM_VOLUME)
      volume_at_update[i] = buf[m++];
    else
      for (int c = 0; c < 9; c++) defgrad[i][c] = buf[m++];
  }
}

/* ---------------------------------------------------------------------- */

int PairCSPHULSPH::pack_reverse_comm(int n, int first, double *buf)
{
  return eta_form->pack_reverse_comm(n, first, buf);
}

void PairCSPHULSPH::unpack_reverse_comm(int n, int *list, double *buf)
{
  eta_form->unpack_reverse_comm(n, list, buf);
}

/* ---------------------------------------------------------------------- */

void PairCSPHULSPH::write_restart_settings(FILE *fp)
{
  PairCSPH::write_restart_settings(fp);
  const double values[8] = {
      double(update_every),  adaptive,      distortion,       double(incremental),
      double(scale_support), eta_form->eta, eta_form->hscale, double(eta_form->local_frame)};
  fwrite(values, sizeof(double), 8, fp);
  fwrite(&last_update, sizeof(bigint), 1, fp);
}

/* ---------------------------------------------------------------------- */

void PairCSPHULSPH::read_restart_settings(FILE *fp)
{
  PairCSPH::read_restart_settings(fp);
  reset_settings();
  double values[8];
  if (comm->me == 0) {
    utils::sfread(FLERR, values, sizeof(double), 8, fp, nullptr, error);
    utils::sfread(FLERR, &last_update, sizeof(bigint), 1, fp, nullptr, error);
  }
  MPI_Bcast(values, 8, MPI_DOUBLE, 0, world);
  MPI_Bcast(&last_update, 1, MPI_LMP_BIGINT, 0, world);
  update_every = static_cast<int>(values[0]);
  adaptive = values[1];
  distortion = values[2];
  incremental = values[3] != 0.0;
  scale_support = values[4] != 0.0;
  eta_form->eta = values[5];
  eta_form->hscale = values[6];
  eta_form->local_frame = values[7] != 0.0;
}

/* ---------------------------------------------------------------------- */

double PairCSPHULSPH::memory_usage()
{
  double bytes = PairCSPH::memory_usage();
  bytes += 11.0 * nmax_update * sizeof(double);
  if (eta_form) bytes += eta_form->memory_usage();
  return bytes;
}
