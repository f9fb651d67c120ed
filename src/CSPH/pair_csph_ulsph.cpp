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
#include "csph_eta_stabilisation.h"
#include "csph_material.h"
#include "csph_stencil.h"
#include "csph_time_step.h"
#include "error.h"
#include "fix_csph_partners.h"
#include "memory.h"
#include "neigh_request.h"
#include "neighbor.h"
#include "update.h"

#include <cmath>
#include <cstring>

using namespace LAMMPS_NS;
using CSPH::Mat3;
using MapRow = Eigen::Map<CSPH::RowMajor3>;
using ConstMapRow = Eigen::Map<const CSPH::RowMajor3>;

// the largest principal log-stretch since its last rebuild past which a particle's row is
// rebuilt (gradient direct): ln 2, partner spacings doubled or halved
static constexpr double DEFAULT_DISTORTION = 0.6931471805599453;

/* ---------------------------------------------------------------------- */

PairCSPHULSPH::PairCSPHULSPH(LAMMPS *lmp) :
    PairCSPH(lmp), update_every(20), adaptive(0.0), distortion(DEFAULT_DISTORTION),
    incremental(false), scale_support(false), eta_form(nullptr), last_update(0),
    updates_this_run(0), rebuilt_this_run(0), kept_this_run(0), updates_total(0.0),
    rebuilt_total(0.0), largest_increment(0.0), volume_at_update(nullptr), metric(nullptr),
    rebuild(nullptr), nmax_update(0), comm_stage(COMM_VOLUME)
{
  hourglass_yield = 0.0;    // see reset_settings()
  comm_forward = 9;
  comm_reverse = 9;
}

/* ---------------------------------------------------------------------- */

PairCSPHULSPH::~PairCSPHULSPH()
{
  delete eta_form;
  memory->destroy(volume_at_update);
  memory->destroy(metric);
  memory->destroy(rebuild);
}

/* ---------------------------------------------------------------------- */

void PairCSPHULSPH::reset_settings()
{
  update_every = 20;
  // the yield limit of the hourglass energy is not the default here: an update forgives the
  // non-affinity gathered since the last one, and with the limit on top the plastic Taylor bar
  // goes unstable (doc/src/pair_csph_ulsph.rst)
  hourglass_yield = 0.0;
  adaptive = 0.0;
  distortion = DEFAULT_DISTORTION;
  incremental = false;
  scale_support = false;
  if (!eta_form) eta_form = new CSPHEtaStabilisation(lmp, *kernel, *active);
  eta_form->eta = 0.0;
  eta_form->hscale = 1.0;
  eta_form->local_frame = false;
}

/* ----------------------------------------------------------------------
   update N, gradient direct|incremental, distortion d, adaptive tol,
   eta value, hscale value, hframe lab|local, scale_support yes|no
------------------------------------------------------------------------- */

bool PairCSPHULSPH::parse_setting(const std::string &key, const std::string &value, int iarg)
{
  if (key == "update") {
    update_every = utils::inumeric(FLERR, value, false, lmp);
    if (update_every < 0)
      error->all(FLERR, iarg + 1, "{}: update interval must be >= 0 (0: none), got {}", command(),
                 value);
  } else if (key == "gradient") {
    if (value != "direct" && value != "incremental")
      error->all(FLERR, iarg + 1, "{}: unknown gradient {}; expected direct or incremental",
                 command(), value);
    incremental = value == "incremental";
  } else if (key == "hframe") {
    if (value != "lab" && value != "local")
      error->all(FLERR, iarg + 1, "{}: unknown hframe {}; expected lab or local", command(), value);
    eta_form->local_frame = value == "local";
  } else if (key == "scale_support") {
    scale_support = utils::logical(FLERR, value, false, lmp) != 0;
  } else {
    double *target = nullptr;
    if (key == "adaptive") target = &adaptive;
    if (key == "distortion") target = &distortion;
    if (key == "eta") target = &eta_form->eta;
    if (key == "hscale") target = &eta_form->hscale;
    if (!target) return false;
    *target = utils::numeric(FLERR, value, false, lmp);
    const bool positive_required = key == "hscale";
    if (!std::isfinite(*target) || *target < 0.0 || (positive_required && *target == 0.0))
      error->all(FLERR, iarg + 1, "{}: {} must be {} and finite, got {}", command(), key,
                 positive_required ? "positive" : ">= 0", value);
  }
  return true;
}

/* ---------------------------------------------------------------------- */

std::string PairCSPHULSPH::setting_keywords() const
{
  return "kernel, active, hourglass, hourglass/yield, update, gradient, distortion, adaptive, eta, "
         "hscale, hframe or scale_support";
}

/* ----------------------------------------------------------------------
   keywords that belong to one form, and the two stabilisations, exclude
   each other; eta without an explicit hourglass turns the penalty off
------------------------------------------------------------------------- */

void PairCSPHULSPH::check_settings() const
{
  const double eta = eta_form->eta;
  for (const char *key : {"eta", "adaptive", "scale_support", "hscale", "hframe"})
    if (!incremental && given(key))
      error->all(FLERR,
                 "{}: {} belongs to gradient incremental (the paper's F = f F_r); the default "
                 "gradient direct updates by distortion",
                 command(), key);
  if (incremental && given("distortion"))
    error->all(FLERR, "{}: distortion belongs to gradient direct, not incremental", command());
  for (const char *key : {"hscale", "hframe"})
    if (eta == 0.0 && given(key))
      error->all(FLERR, "{}: {} sets the eta stabilisation, which is off (eta 0)", command(), key);
  if (eta > 0.0 && hourglass > 0.0 && given("hourglass"))
    error->all(FLERR,
               "{}: eta and hourglass are alternative stabilisations; use hourglass 0 with eta",
               command());
}

/* ---------------------------------------------------------------------- */

CSPHLayout PairCSPHULSPH::layout() const
{
  CSPHLayout rows = PairCSPH::layout();
  rows.eta = incremental && eta_form->eta > 0.0;
  rows.hourglass = rows.hourglass && !rows.eta;
  rows.history = incremental;
  rows.metric = !incremental;
  return rows;
}

/* ----------------------------------------------------------------------
   with the paper's stabilisation, its zig-zag stiffness
------------------------------------------------------------------------- */

double PairCSPHULSPH::stiffest_modulus(int type) const
{
  const double eta = incremental ? eta_form->eta : 0.0;
  return std::max(PairCSPH::stiffest_modulus(type), CSPH::stabilised_modulus(material(type), eta));
}

/* ----------------------------------------------------------------------
   with scale_support, the support follows the particle's volume change, so
   that a compressed or stretched region keeps its ratio of support to
   spacing, on which the paper's stabilisation strongly depends
------------------------------------------------------------------------- */

double PairCSPHULSPH::particle_support(int j) const
{
  const double support = PairCSPH::particle_support(j);
  if (!scale_support) return support;
  const double J =
      ConstMapRow(partners->values(j) + partners->layout().history_values()).determinant();
  return support * std::pow(J, 1.0 / active->count());
}

/* ---------------------------------------------------------------------- */

void PairCSPHULSPH::eta_weights(int j, const CSPHBuiltRow &built, double *row)
{
  const CSPHLayout &rows = partners->layout();
  eta_form->weights(j, built, row, partners->capacity(), rows.eta_weights(),
                    partners->values(j) + rows.history_values(), *built.command);
}

/* ----------------------------------------------------------------------
   the direct form rebuilds rarely (only distorted stencils, unless
   distortion is 0), and updates rarer than a typical reneighboring (every 10
   steps or so) also need their candidates seldom: both build their list only
   when they rebuild; a support scaled with J may outgrow any list, so that
   case bins the atoms instead
------------------------------------------------------------------------- */

bool PairCSPHULSPH::occasional_list() const
{
  const bool every_row = incremental || distortion == 0.0;
  return !every_row || update_every == 0 || update_every >= 10;
}

/* ---------------------------------------------------------------------- */

void PairCSPHULSPH::init_style()
{
  check_settings();
  if (eta_form->eta > 0.0 && !given("hourglass")) hourglass = 0.0;
  PairCSPH::init_style();
  eta_unit = partners->layout().eta ? eta_form : nullptr;
  if ((update_every == 0 && adaptive == 0.0) || scale_support) return;
  if (!occasional_list()) {
    neighbor->add_request(this, NeighConst::REQ_FULL);
    return;
  }
  // built on the spot from current positions, as far as a regular list would reach
  auto request = neighbor->add_request(this, NeighConst::REQ_FULL | NeighConst::REQ_OCCASIONAL);
  request->set_cutoff(largest_support() + (incremental ? 0.0 : neighbor->skin));
}

/* ---------------------------------------------------------------------- */

void PairCSPHULSPH::setup()
{
  PairCSPH::setup();
  updates_this_run = rebuilt_this_run = kept_this_run = 0;
}

/* ----------------------------------------------------------------------
   the first reference is the configuration x0: F_r = I, metric I
------------------------------------------------------------------------- */

void PairCSPHULSPH::reset_reference()
{
  const CSPHLayout &rows = partners->layout();
  const int at = rows.history ? rows.history_values() : rows.metric_values();
  for (int i = 0; i < atom->nlocal; i++) MapRow(partners->values(i) + at).setIdentity();
  last_update = update->ntimestep;
  largest_increment = 0.0;
}

/* ---------------------------------------------------------------------- */

bool PairCSPHULSPH::update_due() const
{
  if (update_every > 0 && update->ntimestep - last_update >= update_every) return true;
  return adaptive > 0.0 && largest_increment > adaptive;
}

/* ---------------------------------------------------------------------- */

void PairCSPHULSPH::compute(int eflag, int vflag)
{
  ev_init(eflag, vflag);
  if (neighbor->ago == 0) partners->refresh_indices(command());
  grow_state();
  if (update_due()) update_reference();
  track_increment = adaptive > 0.0;
  const CSPHLayout &rows = partners->layout();
  if (rows.eta) {
    comm_stage = COMM_ETA;
    eta_form->standard_gradients(this, *partners);
    force_pass<true, true, false>(eflag);
    comm->reverse_comm(this, 9);
    stabilisation_force_pass(eta_form->eta);
  } else if (rows.history) {
    if (rows.hourglass)
      force_pass<true, false, true>(eflag);
    else
      force_pass<true, false, false>(eflag);
  } else {
    direct_pass(eflag, vflag);
  }
  if (track_increment)
    MPI_Allreduce(&max_increment, &largest_increment, 1, MPI_DOUBLE, MPI_MAX, world);
  if (vflag_fdotr && (rows.eta || rows.history)) virial_fdotr_compute();
}

/* ---------------------------------------------------------------------- */

void PairCSPHULSPH::finish()
{
  if (comm->me == 0)
    utils::logmesg(lmp,
                   "{}: {} reference updates in this run (update {}, {}), {} rows rebuilt, {} "
                   "kept (new stencil ill-conditioned)\n",
                   command(), updates_this_run, update_every,
                   incremental ? fmt::format("adaptive {}", adaptive)
                               : fmt::format("distortion {}", distortion),
                   rebuilt_this_run, kept_this_run);
}

/* ---------------------------------------------------------------------- */

void PairCSPHULSPH::update_reference()
{
  grow_update_state();
  if (incremental)
    update_incremental();
  else
    update_direct();
  partners->refresh_indices(command());
  last_update = update->ntimestep;
  largest_increment = 0.0;
  updates_this_run++;
  updates_total += 1.0;
}

/* ----------------------------------------------------------------------
   counts since the style was created: "reference_updates" and
   "rebuilt_rows" (rows of weights rebuilt on all processes)
------------------------------------------------------------------------- */

void *PairCSPHULSPH::extract(const char *name, int &dim)
{
  dim = 0;
  if (strcmp(name, "reference_updates") == 0) return (void *) &updates_total;
  if (strcmp(name, "rebuilt_rows") == 0) return (void *) &rebuilt_total;
  return nullptr;
}
