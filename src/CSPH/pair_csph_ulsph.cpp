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

#include "pair_csph_ulsph.h"

#include "atom.h"
#include "comm.h"
#include "csph_hessian.h"
#include "domain.h"
#include "error.h"
#include "fix_csph_partners.h"
#include "neigh_request.h"
#include "neighbor.h"
#include "update.h"

#include <cmath>
#include <vector>

using namespace LAMMPS_NS;
using CSPH::Mat3;
using CSPH::Vec3;

using CSPH::RowMajor3;

/* ---------------------------------------------------------------------- */

PairCSPHULSPH::PairCSPHULSPH(LAMMPS *lmp) :
    PairCSPH(lmp), update_every(20), adaptive(0.0), eta(0.0), hscale(1.0), local_frame(false),
    scale_support(false), last_update(0), updates_this_run(0), largest_increment(0.0)
{
  comm_forward = 9;
  comm_reverse = 9;
}

/* ---------------------------------------------------------------------- */

void PairCSPHULSPH::settings(int narg, char **arg)
{
  update_every = 20;
  adaptive = 0.0;
  eta = 0.0;
  hscale = 1.0;
  local_frame = false;
  scale_support = false;
  PairCSPH::settings(narg, arg);
}

/* ----------------------------------------------------------------------
   update N, adaptive threshold, eta value, hscale value
------------------------------------------------------------------------- */

bool PairCSPHULSPH::parse_setting(const std::string &key, const std::string &value, int iarg)
{
  if (key == "update") {
    update_every = utils::inumeric(FLERR, value, false, lmp);
    if (update_every < 0)
      error->all(FLERR, iarg + 1, "{}: update interval must be >= 0 (0: none), got {}", command(),
                 value);
    return true;
  }
  if (key == "hframe") {
    if (value != "lab" && value != "local")
      error->all(FLERR, iarg + 1, "{}: unknown hframe {}; expected lab or local", command(), value);
    local_frame = value == "local";
    return true;
  }
  if (key == "scale_support") {
    scale_support = utils::logical(FLERR, value, false, lmp) != 0;
    return true;
  }
  double *target = nullptr;
  if (key == "adaptive") target = &adaptive;
  if (key == "eta") target = &eta;
  if (key == "hscale") target = &hscale;
  if (!target) return false;
  *target = utils::numeric(FLERR, value, false, lmp);
  const bool positive_required = key == "hscale";
  if (!std::isfinite(*target) || *target < 0.0 || (positive_required && *target == 0.0))
    error->all(FLERR, iarg + 1, "{}: {} must be {} and finite, got {}", command(), key,
               positive_required ? "positive" : ">= 0", value);
  return true;
}

/* ---------------------------------------------------------------------- */

std::string PairCSPHULSPH::setting_keywords() const
{
  return "kernel, active, update, adaptive, eta, hscale, hframe or scale_support";
}

/* ----------------------------------------------------------------------
   stabilised weights w_jk = g_jk + eta Hhat_jk h and s_jk = g_jk . h
------------------------------------------------------------------------- */

void PairCSPHULSPH::extra_weights(int j, double support, int n, const int *partners,
                                  const Vec3 *offsets, const double *volumes, const Vec3 *gradient,
                                  double *row)
{
  const Vec3 h = stabilisation_vector(j, support, n, partners);
  hessian_scratch.resize(n);
  Vec3 *hessian_h = hessian_scratch.data();
  const double rcond =
      CSPH::corrected_hessian_times(kernel, support, active, n, offsets, volumes, h, hessian_h);
  if (rcond <= 0.0)
    error->one(FLERR, "{}: the second-moment matrix of the partners of atom {} is singular",
               command(), atom->tag[j]);
  const int stride = weights_per_partner();
  for (int k = 0; k < n; k++) {
    const CSPH::StabilisedWeights sw = CSPH::stabilised_weights(gradient[k], hessian_h[k], h, eta);
    for (int d = 0; d < 3; d++) row[stride * k + 3 + d] = sw.w[d];
    row[stride * k + 6] = sw.s;
  }
}

/* ----------------------------------------------------------------------
   h = hscale R/2 (e1 + e2 + e3) with e_i the laboratory axes (the paper's
   reading), or (hframe local) a frame of atom j's partners in the initial
   configuration X, turned with the rotation of F_r: e1 towards the nearest
   partner, e2 towards the nearest one more than 60 degrees from e1
   (orthogonalised), e3 = e1 x e2, ties to the lower atom ID; it depends
   neither on the orientation of the body nor on its deformation
------------------------------------------------------------------------- */

Vec3 PairCSPHULSPH::stabilisation_vector(int j, double support, int n, const int *partners)
{
  const double length = 0.5 * hscale * support;
  if (!local_frame) return active.project(Vec3::Constant(length));
  double **x0 = atom->x0;
  std::vector<Vec3> &initial = frame_scratch;
  initial.resize(n);
  for (int k = 0; k < n; k++) {
    double delta[3];
    for (int d = 0; d < 3; d++) delta[d] = x0[partners[k]][d] - x0[j][d];
    domain->minimum_image(FLERR, delta);
    initial[k] = active.project(Vec3(delta[0], delta[1], delta[2]));
  }
  const auto nearest = [&](const auto &accept) {
    int best = -1;
    for (int k = 0; k < n; k++)
      if (accept(initial[k]) &&
          (best < 0 || initial[k].norm() < initial[best].norm() * (1.0 - 1.0e-9)))
        best = k;
    return best;
  };
  const Vec3 e1 = initial[nearest([](const Vec3 &) {
                    return true;
                  })].normalized();
  Vec3 h = e1;
  if (active.count() > 1) {
    const int second = nearest([&](const Vec3 &d) {
      return std::abs(d.normalized().dot(e1)) < 0.5;
    });
    if (second < 0)
      error->one(FLERR,
                 "{}: hframe local: atom {} has no partners in two directions at least 60 "
                 "degrees apart",
                 command(), atom->tag[j]);
    const Vec3 e2 = (initial[second] - initial[second].dot(e1) * e1).normalized();
    h += e2;
    if (active.count() > 2) h += e1.cross(e2);
  }
  // the rotation of F_r = U S V^T is U V^T
  const Mat3 history = Eigen::Map<const RowMajor3>(fix_partners->history[j]);
  const Eigen::JacobiSVD<Mat3> svd(history, Eigen::ComputeFullU | Eigen::ComputeFullV);
  return length * (svd.matrixU() * svd.matrixV().transpose() * h);
}

/* ----------------------------------------------------------------------
   with scale_support, the support follows the particle's volume change, so
   that a compressed or stretched region keeps its ratio of support to
   spacing, on which the stabilisation strongly depends
------------------------------------------------------------------------- */

double PairCSPHULSPH::particle_support(int j) const
{
  const double support = PairCSPH::particle_support(j);
  if (!scale_support) return support;
  const double J = Eigen::Map<const RowMajor3>(fix_partners->history[j]).determinant();
  return support * std::pow(J, 1.0 / active.count());
}

/* ----------------------------------------------------------------------
   partners at updates come from a full neighbor list of the current
   configuration, whose cutoff covers the support radius of every type; a
   support scaled with J may outgrow it, so that case bins the atoms instead.
   Without updates no list is built. Updates rarer than a typical
   reneighboring (every 10 steps or so) build the list only when they need it.
------------------------------------------------------------------------- */

bool PairCSPHULSPH::updates_from_neighbor_list() const
{
  return (update_every > 0 || adaptive > 0.0) && !scale_support;
}

bool PairCSPHULSPH::occasional_list() const
{
  return update_every == 0 || update_every >= 10;
}

/* ---------------------------------------------------------------------- */

void PairCSPHULSPH::init_style()
{
  PairCSPH::init_style();
  if (!updates_from_neighbor_list()) return;
  if (!occasional_list()) {
    neighbor->add_request(this, NeighConst::REQ_FULL);
    return;
  }
  // built on the spot from current positions: no skin needed
  auto request = neighbor->add_request(this, NeighConst::REQ_FULL | NeighConst::REQ_OCCASIONAL);
  request->set_cutoff(largest_support());
}

/* ---------------------------------------------------------------------- */

void PairCSPHULSPH::setup()
{
  PairCSPH::setup();
  updates_this_run = 0;
}

/* ----------------------------------------------------------------------
   the first reference is the configuration x0: F_r = I
------------------------------------------------------------------------- */

void PairCSPHULSPH::reset_reference()
{
  for (int i = 0; i < atom->nlocal; i++) fix_partners->reset_history(i);
  last_update = update->ntimestep;
  largest_increment = 0.0;
}

/* ---------------------------------------------------------------------- */

bool PairCSPHULSPH::update_due() const
{
  if (update_every > 0 && update->ntimestep - last_update >= update_every) return true;
  return adaptive > 0.0 && largest_increment > adaptive;
}

/* ----------------------------------------------------------------------
   F_r <- f F_r with the old operator, then partners and weights rebuilt in
   the current configuration with the current volumes: f = I afterwards
------------------------------------------------------------------------- */

void PairCSPHULSPH::update_reference()
{
  const bool stabilised = eta > 0.0;
  if (stabilised) standard_gradients();
  for (int j = 0; j < atom->nlocal; j++) {
    Eigen::Map<RowMajor3> history(fix_partners->history[j]);
    const Mat3 F = incremental_gradient(j, stabilised, eta) * history;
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
  if (updates_from_neighbor_list() && occasional_list()) neighbor->build_one(list);
  build_partners(atom->x, volume_at_update, updates_from_neighbor_list() ? list : nullptr);
  refresh_partner_indices();
  last_update = update->ntimestep;
  largest_increment = 0.0;
  updates_this_run++;
}

/* ---------------------------------------------------------------------- */

void PairCSPHULSPH::compute(int eflag, int vflag)
{
  ev_init(eflag, vflag);
  if (neighbor->ago == 0) refresh_partner_indices();
  grow_state();
  if (update_due()) update_reference();
  if (eta > 0.0) {
    standard_gradients();
    force_pass<true, true>(eflag, eta);
    comm->reverse_comm(this, 9);
    stabilisation_forces(eta);
  } else {
    force_pass<true, false>(eflag, 0.0);
  }
  if (adaptive > 0.0)
    MPI_Allreduce(&max_increment, &largest_increment, 1, MPI_DOUBLE, MPI_MAX, world);
  if (vflag_fdotr) virial_fdotr_compute();
}

/* ---------------------------------------------------------------------- */

void PairCSPHULSPH::finish()
{
  if (comm->me == 0)
    utils::logmesg(lmp, "{}: {} reference updates in this run (update {}, adaptive {})\n",
                   command(), updates_this_run, update_every, adaptive);
}

/* ---------------------------------------------------------------------- */

void PairCSPHULSPH::write_restart_settings(FILE *fp)
{
  PairCSPH::write_restart_settings(fp);
  const double values[6] = {double(update_every), adaptive, eta, hscale, double(local_frame),
                            double(scale_support)};
  fwrite(values, sizeof(double), 6, fp);
  fwrite(&last_update, sizeof(bigint), 1, fp);
}

/* ---------------------------------------------------------------------- */

void PairCSPHULSPH::read_restart_settings(FILE *fp)
{
  PairCSPH::read_restart_settings(fp);
  double values[6] = {0.0, 0.0, 0.0, 1.0, 0.0, 0.0};
  if (comm->me == 0) {
    utils::sfread(FLERR, values, sizeof(double), 6, fp, nullptr, error);
    utils::sfread(FLERR, &last_update, sizeof(bigint), 1, fp, nullptr, error);
  }
  MPI_Bcast(values, 6, MPI_DOUBLE, 0, world);
  MPI_Bcast(&last_update, 1, MPI_LMP_BIGINT, 0, world);
  update_every = static_cast<int>(values[0]);
  adaptive = values[1];
  eta = values[2];
  hscale = values[3];
  local_frame = values[4] != 0.0;
  scale_support = values[5] != 0.0;
}
