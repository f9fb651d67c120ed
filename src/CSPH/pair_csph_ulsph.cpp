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

#include "comm.h"
#include "csph_material.h"
#include "csph_stencil.h"
#include "csph_time_step.h"
#include "error.h"
#include "neighbor.h"
#include "pair_csph_ulsph_convected.h"
#include "pair_csph_ulsph_direct.h"
#include "pair_csph_ulsph_incremental.h"
#include "update.h"

#include <algorithm>
#include <cstring>

using namespace LAMMPS_NS;

// the forms by name, in the order of messages and restart files; the first is the default
static const char *const FORMS[] = {"convected", "direct", "incremental"};
static constexpr int NFORMS = 3;
static constexpr int DEFAULT_UPDATE = 20;

/* ---------------------------------------------------------------------- */

PairCSPHULSPH::PairCSPHULSPH(LAMMPS *lmp) :
    PairCSPH(lmp), update_every(DEFAULT_UPDATE), last_update(0), updates_this_run(0),
    rebuilt_this_run(0), kept_this_run(0), renewed_this_run(0), added_this_run(0),
    dropped_this_run(0), updates_total(0.0), rebuilt_total(0.0), renewed_total(0.0)
{
  choose_form(FORMS[0]);
  hourglass_yield = form->default_hourglass_yield();
  comm_forward = 9;
  comm_reverse = 9;
}

PairCSPHULSPH::~PairCSPHULSPH() = default;

/* ---------------------------------------------------------------------- */

static std::unique_ptr<CSPHULForm> make_form(const std::string &name, LAMMPS *lmp, PairCSPH &pair)
{
  if (name == "direct") return std::make_unique<CSPHULDirect>(lmp, pair);
  if (name == "incremental")
    return std::make_unique<CSPHULIncremental>(lmp, pair, pair.kernel_function(),
                                               pair.active_dims());
  return std::make_unique<CSPHULConvected>(lmp, pair, pair.active_dims());
}

static std::vector<std::string> keywords_of(const std::string &name)
{
  if (name == "direct") return CSPHULDirect::keyword_list();
  if (name == "incremental") return CSPHULIncremental::keyword_list();
  return CSPHULConvected::keyword_list();
}

void PairCSPHULSPH::choose_form(const std::string &name)
{
  form = make_form(name, lmp, *this);
  form->schedule(update_every);
}

const char *PairCSPHULSPH::form_name() const
{
  return form->name();
}

double PairCSPHULSPH::stabilisation_eta() const
{
  return form->eta();
}

/* ----------------------------------------------------------------------
   the form comes first, so that its keywords may come in any order
------------------------------------------------------------------------- */

void PairCSPHULSPH::settings(int narg, char **arg)
{
  std::string name = FORMS[0];
  for (int iarg = 0; iarg + 1 < narg; iarg += 2) {
    if (strcmp(arg[iarg], "gradient") != 0) continue;
    name = arg[iarg + 1];
    if (std::find(FORMS, FORMS + NFORMS, name) == FORMS + NFORMS)
      error->all(FLERR, iarg + 1,
                 "{}: unknown gradient {}; expected convected, direct or incremental", command(),
                 name);
  }
  update_every = DEFAULT_UPDATE;
  choose_form(name);
  PairCSPH::settings(narg, arg);
  form->schedule(update_every);
  form->finish_settings();
  // eta is the alternative to the hourglass energy
  if (form->eta() > 0.0 && !given("hourglass")) hourglass = 0.0;
}

/* ----------------------------------------------------------------------
   update N and gradient here, the rest by the form; a keyword of another
   form is an error
------------------------------------------------------------------------- */

bool PairCSPHULSPH::parse_setting(const std::string &key, const std::string &value, int iarg)
{
  if (key == "gradient") return true;
  if (key == "update") {
    update_every = utils::inumeric(FLERR, value, false, lmp);
    if (update_every < 0)
      error->all(FLERR, iarg + 1, "{}: update interval must be >= 0 (0: none), got {}", command(),
                 value);
    return true;
  }
  if (form->parse(key, value, iarg)) return true;
  for (const char *other : FORMS) {
    const auto keywords = keywords_of(other);
    if (std::find(keywords.begin(), keywords.end(), key) != keywords.end())
      error->all(FLERR, iarg, "{}: {} belongs to gradient {}, not {}", command(), key, other,
                 form->name());
  }
  return false;
}

/* ---------------------------------------------------------------------- */

std::string PairCSPHULSPH::setting_keywords() const
{
  std::string list = "kernel, active, hourglass, hourglass/yield, update, gradient";
  for (const char *other : FORMS)
    for (const auto &key : keywords_of(other)) list += ", " + key;
  const size_t last = list.rfind(", ");
  return list.replace(last, 2, " or ");
}

double PairCSPHULSPH::default_hourglass_yield() const
{
  return form->default_hourglass_yield();
}

double PairCSPHULSPH::continuum_spacing(int j) const
{
  return form->spacing_follows_deformation() ? PairCSPH::continuum_spacing(j) : 0.0;
}

std::string PairCSPHULSPH::settings_text() const
{
  const std::string own = form->settings_text();
  return fmt::format("{} update {} gradient {}{}{}", PairCSPH::settings_text(), update_every,
                     form->name(), own.empty() ? "" : " ", own);
}

/* ---------------------------------------------------------------------- */

CSPHLayout PairCSPHULSPH::layout() const
{
  CSPHLayout rows = PairCSPH::layout();
  form->declare(rows);
  return rows;
}

double PairCSPHULSPH::stiffest_modulus(int type) const
{
  return CSPH::stiffest_modulus(material(type), hourglass, active_dims().count(), form->eta());
}

/* ---------------------------------------------------------------------- */

void PairCSPHULSPH::init_style()
{
  form->check();
  PairCSPH::init_style();
  form->request_list();
}

/* ---------------------------------------------------------------------- */

void PairCSPHULSPH::setup()
{
  PairCSPH::setup();
  updates_this_run = rebuilt_this_run = kept_this_run = renewed_this_run = 0;
  added_this_run = dropped_this_run = 0;
}

CSPHRowRule *PairCSPHULSPH::row_rule()
{
  return form.get();
}

void PairCSPHULSPH::begin_reference()
{
  form->begin_reference();
  last_update = update->ntimestep;
}

/* ----------------------------------------------------------------------
   pair_style hybrid trims the lists of a sub-style to its cutoff: the
   cutoff reaches as far as the form's candidate list, margin included
------------------------------------------------------------------------- */

double PairCSPHULSPH::init_one(int i, int j)
{
  return std::max(PairCSPH::init_one(i, j), form->list_reach());
}

/* ---------------------------------------------------------------------- */

void PairCSPHULSPH::compute(int eflag, int vflag)
{
  ev_init(eflag, vflag);
  if (neighbor->ago == 0) partners->refresh_indices(command());
  const bool regular = update_every > 0 && update->ntimestep - last_update >= update_every;
  if (regular || form->due()) update_reference();
  form->compute(eflag, vflag);
}

/* ---------------------------------------------------------------------- */

void PairCSPHULSPH::update_reference()
{
  const CSPHULForm::Rebuilt rebuilt = form->rebuild();
  partners->refresh_indices(command());
  last_update = update->ntimestep;
  updates_this_run++;
  updates_total += 1.0;
  rebuilt_this_run += rebuilt.rows;
  rebuilt_total += double(rebuilt.rows);
  kept_this_run += rebuilt.kept;
  renewed_this_run += rebuilt.renewed;
  added_this_run += rebuilt.added;
  dropped_this_run += rebuilt.dropped;
  renewed_total += double(rebuilt.renewed);
}

/* ---------------------------------------------------------------------- */

void PairCSPHULSPH::finish()
{
  if (comm->me != 0) return;
  const std::string renewed = form->renews_weights()
      ? fmt::format(", {} with renewed weights, {} partners joined and {} left rows",
                    renewed_this_run, added_this_run, dropped_this_run)
      : "";
  utils::logmesg(lmp,
                 "{}: {} reference updates in this run ({}), {} rows rebuilt{}, {} kept (new "
                 "stencil ill-conditioned)\n",
                 command(), updates_this_run, settings_text(), rebuilt_this_run, renewed,
                 kept_this_run);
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
  if (strcmp(name, "renewed_rows") == 0) return (void *) &renewed_total;
  return nullptr;
}

/* ---------------------------------------------------------------------- */

void PairCSPHULSPH::deformation_gradient(int i, double *F) const
{
  form->deformation_gradient(i, F);
}

void PairCSPHULSPH::forward_deformation()
{
  form->forward_deformation();
}

void PairCSPHULSPH::plastic_gradient(int i, double *F) const
{
  form->plastic_gradient(i, F);
}

/* ---------------------------------------------------------------------- */

int PairCSPHULSPH::pack_forward_comm(int n, int *list, double *buf, int, int *)
{
  return form->pack_forward_comm(n, list, buf);
}

void PairCSPHULSPH::unpack_forward_comm(int n, int first, double *buf)
{
  form->unpack_forward_comm(n, first, buf);
}

int PairCSPHULSPH::pack_reverse_comm(int n, int first, double *buf)
{
  return form->pack_reverse_comm(n, first, buf);
}

void PairCSPHULSPH::unpack_reverse_comm(int n, int *list, double *buf)
{
  form->unpack_reverse_comm(n, list, buf);
}

/* ----------------------------------------------------------------------
   the settings of the base, the form, the interval and the step of the last
   update, then the form's own
------------------------------------------------------------------------- */

void PairCSPHULSPH::write_restart_settings(FILE *fp)
{
  PairCSPH::write_restart_settings(fp);
  const int which = int(std::find(FORMS, FORMS + NFORMS, std::string(form->name())) - FORMS);
  fwrite(&which, sizeof(int), 1, fp);
  fwrite(&update_every, sizeof(int), 1, fp);
  fwrite(&last_update, sizeof(bigint), 1, fp);
  form->write_settings(fp);
}

void PairCSPHULSPH::read_restart_settings(FILE *fp)
{
  PairCSPH::read_restart_settings(fp);
  int values[2] = {0, DEFAULT_UPDATE};
  if (comm->me == 0) {
    utils::sfread(FLERR, values, sizeof(int), 2, fp, nullptr, error);
    utils::sfread(FLERR, &last_update, sizeof(bigint), 1, fp, nullptr, error);
  }
  MPI_Bcast(values, 2, MPI_INT, 0, world);
  MPI_Bcast(&last_update, 1, MPI_LMP_BIGINT, 0, world);
  if (values[0] < 0 || values[0] >= NFORMS)
    error->all(FLERR, "{}: restart file names an unknown form {}", command(), values[0]);
  update_every = values[1];
  choose_form(FORMS[values[0]]);
  form->read_settings(fp);
}

/* ---------------------------------------------------------------------- */

double PairCSPHULSPH::memory_usage()
{
  return PairCSPH::memory_usage() + form->memory_usage();
}
