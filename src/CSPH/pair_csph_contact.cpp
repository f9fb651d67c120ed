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

#include "pair_csph_contact.h"

#include "atom.h"
#include "comm.h"
#include "csph_contact.h"
#include "csph_material.h"
#include "csph_stencil.h"
#include "domain.h"
#include "error.h"
#include "force.h"
#include "memory.h"
#include "neigh_list.h"
#include "neighbor.h"
#include "pair_csph.h"

#include <algorithm>
#include <cfloat>
#include <cmath>
#include <cstring>

using namespace LAMMPS_NS;

// the default slip velocity of the friction, as a fraction of the fastest wave speed
static constexpr double DEFAULT_SLIP_FRACTION = 1.0e-3;
// in a body with self contact, particles that started more than this many supports apart
// touch and never become partners; those closer are left to the stencil (the two sets are
// disjoint, so that no rebuild of the updated Lagrangian turns a contact into partners)
static constexpr double SELF_CONTACT_REACH = 3.0;

/* ---------------------------------------------------------------------- */

PairCSPHContact::PairCSPHContact(LAMMPS *lmp) :
    Pair(lmp), kappa(1.0), distance_factor(1.0), friction(0.0), slip(0.0), slip_used(0.0),
    body(nullptr), touching(0)
{
  single_enable = 0;
  restartinfo = 1;
  one_coeff = 0;
  manybody_flag = 0;
  // compute pair csph/contact: the number of touching pairs (visits that count, halved)
  nextra = 1;
  pvector = new double[nextra];
}

PairCSPHContact::~PairCSPHContact()
{
  delete[] pvector;
  if (allocated) {
    memory->destroy(setflag);
    memory->destroy(cutsq);
  }
}

/* ---------------------------------------------------------------------- */

void PairCSPHContact::allocate()
{
  allocated = 1;
  const int n = atom->ntypes + 1;
  memory->create(setflag, n, n, "pair:setflag");
  memory->create(cutsq, n, n, "pair:cutsq");
  for (int i = 0; i < n; i++)
    for (int j = 0; j < n; j++) setflag[i][j] = 0;
}

/* ----------------------------------------------------------------------
   pair_style csph/contact [stiffness K] [distance F] [friction MU] [slip V]
------------------------------------------------------------------------- */

void PairCSPHContact::settings(int narg, char **arg)
{
  kappa = distance_factor = 1.0;
  friction = slip = 0.0;
  for (int iarg = 0; iarg < narg; iarg += 2) {
    const std::string key = arg[iarg];
    if (iarg + 1 >= narg) utils::missing_cmd_args(FLERR, "pair_style csph/contact " + key, error);
    const double value = utils::numeric(FLERR, arg[iarg + 1], false, lmp);
    const bool positive = value > 0.0 && std::isfinite(value);
    if (key == "stiffness" || key == "distance") {
      if (!positive)
        error->all(FLERR, iarg + 1, "Pair style csph/contact: {} must be positive, got {}", key,
                   arg[iarg + 1]);
      (key == "stiffness" ? kappa : distance_factor) = value;
    } else if (key == "friction" || key == "slip") {
      if (!(value >= 0.0) || !std::isfinite(value))
        error->all(FLERR, iarg + 1, "Pair style csph/contact: {} must be >= 0, got {}", key,
                   arg[iarg + 1]);
      (key == "friction" ? friction : slip) = value;
    } else {
      error->all(FLERR, iarg,
                 "Pair style csph/contact: unknown keyword {}; expected stiffness, distance, "
                 "friction or slip",
                 key);
    }
  }
}

/* ----------------------------------------------------------------------
   pair_coeff I J: types I and J touch (I = J: self contact of body I)
------------------------------------------------------------------------- */

void PairCSPHContact::coeff(int narg, char **arg)
{
  if (narg != 2)
    error->all(FLERR, "Pair_coeff for csph/contact takes two types and nothing else, got {} words",
               narg);
  if (!allocated) allocate();
  int ilo, ihi, jlo, jhi;
  utils::bounds(FLERR, arg[0], 1, atom->ntypes, ilo, ihi, error);
  utils::bounds(FLERR, arg[1], 1, atom->ntypes, jlo, jhi, error);
  for (int i = ilo; i <= ihi; i++)
    for (int j = std::max(jlo, i); j <= jhi; j++) setflag[i][j] = 1;
}

/* ---------------------------------------------------------------------- */

PairCSPHContact *PairCSPHContact::find(LAMMPS *lmp)
{
  return dynamic_cast<PairCSPHContact *>(lmp->force->pair_match("csph/contact", 1));
}

/* ----------------------------------------------------------------------
   the body style must know which types are separate before it builds
   stencils, and the list is full: each pair is visited from both atoms
------------------------------------------------------------------------- */

void PairCSPHContact::init_style()
{
  if (!atom->style_match("csph"))
    error->all(FLERR, "Pair style csph/contact requires atom style csph");
  body = PairCSPH::instance(lmp, "Pair style csph/contact");
  if (friction > 0.0 && !comm->ghost_velocity)
    error->all(FLERR, "Pair style csph/contact: friction requires comm_modify vel yes");
  type_properties();
  const int n = atom->ntypes;
  std::vector<char> separate((n + 1) * (n + 1), 0);
  for (int i = 1; i <= n; i++)
    for (int j = i + 1; j <= n; j++)
      if (setflag[i][j]) separate[i * (n + 1) + j] = separate[j * (n + 1) + i] = 1;
  self_reach.assign(n + 1, 0.0);
  for (int t = 1; t <= n; t++)
    if (setflag[t][t]) self_reach[t] = SELF_CONTACT_REACH * body->support(t);
  body->set_contact_bodies(separate, self_reach);
  neighbor->add_request(this, NeighConst::REQ_FULL);
}

/* ----------------------------------------------------------------------
   per type: the largest spacing of its atoms and its material's P-wave
   modulus; the default slip from the fastest wave speed
------------------------------------------------------------------------- */

void PairCSPHContact::type_properties()
{
  const int n = atom->ntypes;
  std::vector<double> local(n + 1, 0.0);
  modulus.assign(n + 1, 0.0);
  for (int t = 1; t <= n; t++) {
    bool used = false;
    for (int u = 1; u <= n; u++) used = used || setflag[std::min(t, u)][std::max(t, u)];
    if (!used) continue;
    if (!body->setflag[t][t])
      error->all(FLERR, "Pair style csph/contact: type {} has contact coefficients but no {}", t,
                 "material of the csph pair style");
    modulus[t] = body->material(t).wave_modulus();
  }
  double speed = 0.0;
  for (int i = 0; i < atom->nlocal; i++) {
    const int t = atom->type[i];
    if (modulus[t] <= 0.0) continue;
    local[t] = std::max(local[t], spacing(i));
    speed = std::max(speed, std::sqrt(force->ftm2v * modulus[t] * atom->vfrac[i] / atom->rmass[i]));
  }
  spacing_max.assign(n + 1, 0.0);
  MPI_Allreduce(local.data(), spacing_max.data(), n + 1, MPI_DOUBLE, MPI_MAX, world);
  double fastest = 0.0;
  MPI_Allreduce(&speed, &fastest, 1, MPI_DOUBLE, MPI_MAX, world);
  slip_used = slip > 0.0 ? slip : DEFAULT_SLIP_FRACTION * fastest;
}

/* ---------------------------------------------------------------------- */

double PairCSPHContact::init_one(int i, int j)
{
  if (!setflag[i][j]) return 0.0;
  return distance_factor * std::max(spacing_max[i], spacing_max[j]);
}

/* ---------------------------------------------------------------------- */

double PairCSPHContact::spacing(int i) const
{
  return CSPH::contact_spacing(atom->vfrac[i], domain->dimension);
}

double PairCSPHContact::pair_stiffness(int ti, int tj, double spacing_mean) const
{
  return CSPH::contact_stiffness(kappa, modulus[ti], modulus[tj], spacing_mean, domain->dimension);
}

// whether atoms i and j of one body started within its self contact reach
bool PairCSPHContact::started_near(int i, int j) const
{
  const double reach = self_reach[atom->type[i]];
  return body->initial_distance_squared(i, j) < reach * reach;
}

// whether the stencil row of owned atom i lists atom j (rows are in ascending ID order)
bool PairCSPHContact::partners(int i, int j) const
{
  const CSPHStencil &stencil = body->stencil();
  const tagint *ids = stencil.ids(i);
  return std::binary_search(ids, ids + stencil.count(i), atom->tag[j]);
}

/* ---------------------------------------------------------------------- */

void PairCSPHContact::compute(int eflag, int vflag)
{
  ev_init(eflag, vflag);
  stiffness_sum.assign(atom->nlocal, 0.0);
  largest_overlap.assign(atom->nlocal, 0.0);
  touching = 0;
  for (int ii = 0; ii < list->inum; ii++) {
    const int i = list->ilist[ii];
    const int *jlist = list->firstneigh[i];
    for (int jj = 0; jj < list->numneigh[i]; jj++) visit(i, jlist[jj] & NEIGHMASK);
  }
  pvector[0] = 0.5 * double(touching);
  if (vflag_fdotr) virial_fdotr_compute();
}

/* ----------------------------------------------------------------------
   one visit of the pair (i owned, j) from i: half the penalty (and half
   the friction) on both atoms, unless i's stencil row lists j
------------------------------------------------------------------------- */

void PairCSPHContact::visit(int i, int j)
{
  double **x = atom->x;
  const int ti = atom->type[i], tj = atom->type[j];
  const double delta[3] = {x[i][0] - x[j][0], x[i][1] - x[j][1], x[i][2] - x[j][2]};
  const double r2 = delta[0] * delta[0] + delta[1] * delta[1] + delta[2] * delta[2];
  if (r2 >= cutsq[ti][tj]) return;
  const double spacing_mean = 0.5 * (spacing(i) + spacing(j));
  const double touching_distance = distance_factor * spacing_mean;
  const double k = pair_stiffness(ti, tj, spacing_mean);
  CSPH::PenaltyContact contact;
  if (!CSPH::penalty_contact(k, touching_distance, r2, contact)) return;
  if (atom->tag[i] == atom->tag[j] || (ti == tj && started_near(i, j)) || partners(i, j)) return;
  double pull[3];
  for (int d = 0; d < 3; d++) pull[d] = 0.5 * contact.force_over_r * delta[d];
  if (friction > 0.0) {
    double **v = atom->v;
    const double dv[3] = {v[i][0] - v[j][0], v[i][1] - v[j][1], v[i][2] - v[j][2]};
    double tangential[3];
    CSPH::coulomb_friction(friction, slip_used, contact.normal_force, delta, dv, tangential);
    for (int d = 0; d < 3; d++) pull[d] += 0.5 * tangential[d];
  }
  // half the pair's force: the visit from j adds the other half
  double **f = atom->f;
  for (int d = 0; d < 3; d++) {
    f[i][d] += pull[d];
    f[j][d] -= pull[d];
  }
  stiffness_sum[i] += k;
  // (d - r) / d from the penalty's k (d - r)
  largest_overlap[i] = std::max(largest_overlap[i], contact.normal_force / (k * touching_distance));
  touching++;
  if (evflag)
    ev_tally_xyz(i, j, atom->nlocal, force->newton_pair, 0.5 * contact.energy, 0.0, pull[0],
                 pull[1], pull[2], delta[0], delta[1], delta[2]);
}

/* ---------------------------------------------------------------------- */

double PairCSPHContact::contact_time(int groupbit) const
{
  double local_min = DBL_MAX;
  const int n = std::min(atom->nlocal, int(stiffness_sum.size()));
  for (int i = 0; i < n; i++)
    if ((atom->mask[i] & groupbit) && stiffness_sum[i] > 0.0)
      local_min =
          std::min(local_min, CSPH::contact_time(atom->rmass[i], stiffness_sum[i], force->ftm2v));
  double global_min = DBL_MAX;
  MPI_Allreduce(&local_min, &global_min, 1, MPI_DOUBLE, MPI_MIN, world);
  return global_min == DBL_MAX ? 0.0 : global_min;
}

/* ---------------------------------------------------------------------- */

void PairCSPHContact::write_restart_settings(FILE *fp)
{
  const double values[4] = {kappa, distance_factor, friction, slip};
  fwrite(values, sizeof(double), 4, fp);
}

void PairCSPHContact::read_restart_settings(FILE *fp)
{
  double values[4] = {1.0, 1.0, 0.0, 0.0};
  if (comm->me == 0) utils::sfread(FLERR, values, sizeof(double), 4, fp, nullptr, error);
  MPI_Bcast(values, 4, MPI_DOUBLE, 0, world);
  kappa = values[0];
  distance_factor = values[1];
  friction = values[2];
  slip = values[3];
}

void PairCSPHContact::write_restart(FILE *fp)
{
  write_restart_settings(fp);
  for (int i = 1; i <= atom->ntypes; i++)
    for (int j = i; j <= atom->ntypes; j++) fwrite(&setflag[i][j], sizeof(int), 1, fp);
}

void PairCSPHContact::read_restart(FILE *fp)
{
  read_restart_settings(fp);
  allocate();
  for (int i = 1; i <= atom->ntypes; i++)
    for (int j = i; j <= atom->ntypes; j++) {
      if (comm->me == 0) utils::sfread(FLERR, &setflag[i][j], sizeof(int), 1, fp, nullptr, error);
      MPI_Bcast(&setflag[i][j], 1, MPI_INT, 0, world);
    }
}

/* ---------------------------------------------------------------------- */

double PairCSPHContact::memory_usage()
{
  return Pair::memory_usage() +
      double(stiffness_sum.capacity() + largest_overlap.capacity()) * sizeof(double);
}
