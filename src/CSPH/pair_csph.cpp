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

#include "pair_csph.h"

#include "atom.h"
#include "comm.h"
#include "csph_cell_list.h"
#include "csph_material_reader.h"
#include "domain.h"
#include "error.h"
#include "fix_csph_partners.h"
#include "force.h"
#include "memory.h"
#include "modify.h"
#include "neigh_list.h"
#include "neighbor.h"
#include "update.h"

#include <algorithm>
#include <array>
#include <cfloat>
#include <cmath>
#include <cstring>

using namespace LAMMPS_NS;
using CSPH::Vec3;

// below this reciprocal condition number a correction matrix is treated as singular
static constexpr double RCOND_MIN = 1.0e-8;
// partners closer to the support radius than this fraction of it are left out
static constexpr double SUPPORT_TIE = 1.0e-10;
// below this one it is reported as ill-conditioned
static constexpr double RCOND_WARN = 1.0e-4;
static const char *const PARTNER_FIX_ID = "CSPH_PARTNERS";

/* ---------------------------------------------------------------------- */

PairCSPH::PairCSPH(LAMMPS *lmp) :
    Pair(lmp), support_radius(nullptr), fix_partners(nullptr), defgrad(nullptr), fstd(nullptr),
    qsum(nullptr), volume_at_update(nullptr), max_increment(0.0), comm_stage(COMM_GRADIENT),
    nmax_state(0), partner_offset(nullptr), partner_index(nullptr), maxindex(0)
{
  single_enable = 0;
  restartinfo = 1;
  manybody_flag = 1;
  one_coeff = 0;
  centroidstressflag = CENTROID_NOTAVAIL;
}

/* ---------------------------------------------------------------------- */

PairCSPH::~PairCSPH()
{
  if (fix_partners && modify->get_fix_by_id(PARTNER_FIX_ID)) modify->delete_fix(PARTNER_FIX_ID);
  if (allocated) {
    memory->destroy(setflag);
    memory->destroy(cutsq);
    memory->destroy(support_radius);
  }
  memory->destroy(defgrad);
  memory->destroy(fstd);
  memory->destroy(qsum);
  memory->destroy(volume_at_update);
  memory->destroy(partner_offset);
  memory->destroy(partner_index);
}

/* ---------------------------------------------------------------------- */

std::string PairCSPH::command() const
{
  return fmt::format("Pair style {}", force->pair_style);
}

/* ---------------------------------------------------------------------- */

void PairCSPH::allocate()
{
  allocated = 1;
  const int n = atom->ntypes + 1;
  memory->create(setflag, n, n, "pair:setflag");
  memory->create(cutsq, n, n, "pair:cutsq");
  memory->create(support_radius, n, "pair:support_radius");
  for (int i = 0; i < n; i++) {
    support_radius[i] = 0.0;
    for (int j = 0; j < n; j++) setflag[i][j] = 0;
  }
  materials.assign(n, CSPH::Material());
}

/* ----------------------------------------------------------------------
   pair_style csph/... [kernel cubic|wendland] [active x|y|z|xy|xz|yz|xyz]
------------------------------------------------------------------------- */

void PairCSPH::settings(int narg, char **arg)
{
  auto type = CSPH::KernelType::CUBIC_SPLINE;
  const bool three_d = domain->dimension == 3;
  bool flags[3] = {true, true, three_d};
  for (int iarg = 0; iarg < narg; iarg += 2) {
    const std::string key = arg[iarg];
    if (iarg + 1 >= narg) error->all(FLERR, iarg, "{}: missing value after {}", command(), key);
    const std::string value = arg[iarg + 1];
    if (key == "kernel") {
      if (value == "cubic")
        type = CSPH::KernelType::CUBIC_SPLINE;
      else if (value == "wendland")
        type = CSPH::KernelType::WENDLAND_C2;
      else
        error->all(FLERR, iarg + 1, "{}: unknown kernel {}; expected cubic or wendland", command(),
                   value);
    } else if (key == "active") {
      bool valid =
          !value.empty() && value.find_first_not_of(three_d ? "xyz" : "xy") == std::string::npos;
      for (int d = 0; d < 3; d++) {
        flags[d] = value.find("xyz"[d]) != std::string::npos;
        if (std::count(value.begin(), value.end(), "xyz"[d]) > 1) valid = false;
      }
      if (!valid)
        error->all(FLERR, iarg + 1, "{}: invalid active directions {}; expected {}", command(),
                   value, three_d ? "x, y, z, xy, xz, yz or xyz" : "x, y or xy (2d simulation)");
    } else if (!parse_setting(key, value, iarg)) {
      error->all(FLERR, iarg, "{}: unknown keyword {}; expected {}", command(), key,
                 setting_keywords());
    }
  }
  active = CSPH::ActiveDims(flags[0], flags[1], flags[2]);
  kernel = CSPH::Kernel(type, active.count());
  // weights built with other settings are stale: rebuild them at the next run
  if (fix_partners) fix_partners->mark_stale();
}

/* ----------------------------------------------------------------------
   pair_coeff I J <model> <parameters> support R
   pair_coeff I J file <material file> <entry> support R
   the material of a particle is that of its own type: only I = J is set
------------------------------------------------------------------------- */

void PairCSPH::coeff(int narg, char **arg)
{
  const std::string cmd = fmt::format("Pair_coeff for {}", force->pair_style);
  if (narg < 3) utils::missing_cmd_args(FLERR, "pair_coeff", error);
  if (!allocated) allocate();
  int ilo, ihi, jlo, jhi;
  utils::bounds(FLERR, arg[0], 1, atom->ntypes, ilo, ihi, error);
  utils::bounds(FLERR, arg[1], 1, atom->ntypes, jlo, jhi, error);

  const std::vector<std::string> words(arg + 2, arg + narg);
  const CSPHMaterialReader reader(lmp, cmd);
  CSPH::Material material;
  size_t pos = 0;
  if (words[0] == "file") {
    if (words.size() < 3) error->all(FLERR, "{}: expected file <filename> <entry>", cmd);
    material = reader.read_file(words[1], words[2]);
    pos = 3;
  } else {
    material = reader.parse(words, pos, "in pair_coeff");
  }
  double support = 0.0;
  while (pos < words.size()) {
    if (words[pos] != "support")
      error->all(FLERR, int(pos) + 2, "{}: unknown keyword {}; expected support", cmd, words[pos]);
    support = reader.positive_value(words, pos, "in pair_coeff");
    pos += 2;
  }
  if (support <= 0.0) error->all(FLERR, "{}: missing 'support <radius>'", cmd);

  int count = 0;
  for (int t = std::max(ilo, jlo); t <= std::min(ihi, jhi); t++, count++) {
    materials[t] = material;
    support_radius[t] = support;
    setflag[t][t] = 1;
  }
  if (count == 0)
    error->all(FLERR,
               "{}: a particle's material is that of its own type: use I = J "
               "(e.g. pair_coeff 1 1 or * *), got {} {}",
               cmd, arg[0], arg[1]);
  for (int i = 1; i <= atom->ntypes; i++)
    for (int j = 1; j <= atom->ntypes; j++) setflag[i][j] = setflag[i][i] && setflag[j][j];
  if (fix_partners) fix_partners->mark_stale();
}

/* ---------------------------------------------------------------------- */

void PairCSPH::init_style()
{
  if (!atom->style_match("csph")) error->all(FLERR, "{} requires atom style csph", command());
  if (force->newton_pair == 0)
    error->all(FLERR,
               "{} requires newton pair on: forces on ghost partners are summed back "
               "to their owners",
               command());
  if (atom->map_style == Atom::MAP_NONE)
    error->all(FLERR, "{} requires an atom map, see atom_modify", command());
  if (domain->dimension == 2 && active[2])
    error->all(FLERR, "{}: z cannot be active in a 2d simulation", command());

  if (!fix_partners) {
    fix_partners = dynamic_cast<FixCSPHPartners *>(modify->get_fix_by_id(PARTNER_FIX_ID));
    if (!fix_partners)
      fix_partners = dynamic_cast<FixCSPHPartners *>(
          modify->add_fix(fmt::format("{} all CSPH/PARTNERS", PARTNER_FIX_ID)));
  }
  fix_partners->configure(weights_per_partner(), has_history());
  // the minimum image of a reference offset must be unique
  const int periodic[3] = {domain->xperiodic, domain->yperiodic, domain->zperiodic};
  for (int d = 0; d < domain->dimension; d++)
    if (periodic[d] && domain->prd[d] <= 2.0 * largest_support())
      error->all(FLERR,
                 "{}: periodic box length {} in {} must exceed twice the largest support "
                 "radius {}",
                 command(), domain->prd[d], "xyz"[d], largest_support());
}

/* ---------------------------------------------------------------------- */

double PairCSPH::particle_support(int j) const
{
  return support_radius[atom->type[j]];
}

/* ---------------------------------------------------------------------- */

double PairCSPH::largest_support() const
{
  double largest = 0.0;
  for (int t = 1; t <= atom->ntypes; t++) largest = std::max(largest, support_radius[t]);
  return largest;
}

/* ---------------------------------------------------------------------- */

double PairCSPH::init_one(int i, int j)
{
  return std::max(support_radius[i], support_radius[j]);
}

/* ----------------------------------------------------------------------
   the reference configuration is the one of the first run
------------------------------------------------------------------------- */

void PairCSPH::setup()
{
  if (!fix_partners->is_built()) {
    reset_reference();
    build_partners(atom->x0, atom->vfrac);
  }
  grow_state();
}

/* ----------------------------------------------------------------------
   partners of owned atom j among its candidates (local or ghost indices):
   other atoms within its support radius in the configuration positions, in
   ascending ID order so that every sum is independent of how atoms are spread
   over processes. Reference positions x0 of ghosts are not shifted across
   periodic boundaries (minimum_image); current ones are.
------------------------------------------------------------------------- */

int PairCSPH::find_partners(int j, double **positions, const int *candidates, int ncandidate,
                            bool minimum_image, std::vector<int> &found, std::vector<Vec3> &offsets)
{
  const tagint *tag = atom->tag;
  const double support = particle_support(j);
  const bool held_directions = active.count() < 3;
  inside_scratch.clear();
  for (int c = 0; c < ncandidate; c++) {
    const int k = candidates[c];
    if (tag[k] == tag[j]) continue;
    double delta[3] = {positions[k][0] - positions[j][0], positions[k][1] - positions[j][1],
                       positions[k][2] - positions[j][2]};
    if (minimum_image) domain->minimum_image(FLERR, delta);
    const Vec3 offset(delta[0], delta[1], delta[2]);
    const Vec3 in_plane = active.project(offset);
    // lattice neighbours exactly at the support radius carry no kernel weight but would enter
    // the unweighted moment of the Hessian correction depending on round-off: leave them out
    if (in_plane.norm() >= support * (1.0 - SUPPORT_TIE)) continue;
    if (held_directions && (offset - in_plane).norm() > 1.0e-8 * support)
      error->one(FLERR,
                 "{}: atoms {} and {} are offset by {} in a held direction: with the "
                 "active keyword the body must be a single line or layer of particles",
                 command(), tag[j], tag[k], (offset - in_plane).norm());
    inside_scratch.push_back({tag[k], k, in_plane});
  }
  // ghost images of one atom share its ID: keep the one with the lowest index
  const auto by_id = [](const Candidate &a, const Candidate &b) {
    return a.id < b.id || (a.id == b.id && a.index < b.index);
  };
  std::sort(inside_scratch.begin(), inside_scratch.end(), by_id);
  int count = 0;
  for (size_t c = 0; c < inside_scratch.size(); c++) {
    if (c > 0 && inside_scratch[c].id == inside_scratch[c - 1].id) continue;
    found.push_back(inside_scratch[c].index);
    offsets.push_back(inside_scratch[c].offset);
    count++;
  }
  return count;
}

/* ----------------------------------------------------------------------
   partners and weights of all owned atoms in the configuration positions with
   the given per-atom volumes (owned and ghost). Candidates come from the
   neighbor list when one is given (current positions, cutoff >= support),
   else from bins over positions.
------------------------------------------------------------------------- */

void PairCSPH::build_partners(double **positions, const double *volumes, const NeighList *current)
{
  const int nlocal = atom->nlocal;
  const tagint *tag = atom->tag;

  // kept between builds: an update rebuilds lists of millions of entries
  std::vector<int> &count = build_count, &partners = build_found;
  std::vector<Vec3> &offsets = build_offsets;
  count.assign(nlocal, 0);
  partners.clear();
  offsets.clear();
  int mymax = 0;
  std::vector<int> &candidates = build_candidates;
  const auto collect = [&](int j, bool minimum_image) {
    count[j] = find_partners(j, positions, candidates.data(), int(candidates.size()), minimum_image,
                             partners, offsets);
    mymax = std::max(mymax, count[j]);
  };
  if (current) {
    for (int j = 0; j < nlocal; j++) {
      const int *row = current->firstneigh[j];
      candidates.resize(current->numneigh[j]);
      for (int c = 0; c < current->numneigh[j]; c++) candidates[c] = row[c] & NEIGHMASK;
      collect(j, false);
    }
  } else {
    const int nall = nlocal + atom->nghost;
    std::vector<std::array<double, 3>> points(nall);
    for (int i = 0; i < nall; i++)
      for (int d = 0; d < 3; d++) points[i][d] = positions[i][d];
    const bool periodic[3] = {domain->xperiodic != 0, domain->yperiodic != 0,
                              domain->zperiodic != 0};
    double bin = largest_support();
    for (int j = 0; j < nlocal; j++) bin = std::max(bin, particle_support(j));
    const CSPH::CellList cells(points, bin, periodic, domain->boxlo, domain->boxhi);
    for (int j = 0; j < nlocal; j++) {
      cells.near(points[j], candidates);
      collect(j, true);
    }
  }
  int maxpartner = 0;
  MPI_Allreduce(&mymax, &maxpartner, 1, MPI_INT, MPI_MAX, world);
  fix_partners->reserve(maxpartner);

  double worst = 1.0;
  tagint worst_atom = 0;
  int poor = 0;
  for (int j = 0, first = 0; j < nlocal; first += count[j], j++) {
    const double rcond = store_partners(j, count[j], &partners[first], &offsets[first], volumes);
    if (rcond >= RCOND_WARN) continue;
    poor++;
    if (rcond < worst) {
      worst = rcond;
      worst_atom = tag[j];
    }
  }
  warn_ill_conditioned(poor, worst, worst_atom);
  fix_partners->mark_built();
}

/* ----------------------------------------------------------------------
   weights of owned atom j from its partners; returns the reciprocal
   condition number of its correction matrix
------------------------------------------------------------------------- */

double PairCSPH::store_partners(int j, int n, const int *partners, const Vec3 *offsets,
                                const double *all_volumes)
{
  const tagint *tag = atom->tag;
  const double support = particle_support(j);
  if (n == 0)
    error->one(FLERR, "{}: atom {} has no partners within its support radius {}", command(), tag[j],
               support);
  volume_scratch.resize(n);
  weight_scratch.resize(n);
  double *volumes = volume_scratch.data();
  Vec3 *weights = weight_scratch.data();
  for (int k = 0; k < n; k++) volumes[k] = all_volumes[partners[k]];
  const double rcond =
      CSPH::corrected_gradient_weights(kernel, support, active, n, offsets, volumes, weights);
  if (rcond < RCOND_MIN)
    error->one(FLERR,
               "{}: gradient correction matrix of atom {} is singular (reciprocal "
               "condition {:.3g}) with {} partners within support {}: the partners are too few "
               "or lie on a line or plane; increase the support radius, or use the active "
               "keyword for a 1-D or 2-D body",
               command(), tag[j], rcond, n, support);
  fix_partners->npartner[j] = n;
  const int stride = fix_partners->weights_per_partner();
  double *row = fix_partners->weight[j];
  for (int k = 0; k < n; k++) {
    fix_partners->partner[j][k] = tag[partners[k]];
    for (int d = 0; d < 3; d++) row[stride * k + d] = weights[k][d];
  }
  if (stride > 3) extra_weights(j, support, n, partners, offsets, volumes, weights, row);
  return rcond;
}

/* ----------------------------------------------------------------------
   one warning for all processes: how many particles, and the worst one
------------------------------------------------------------------------- */

void PairCSPH::warn_ill_conditioned(int poor, double worst, tagint worst_atom) const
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
                   command(), total, atom_id, global_worst);
}

/* ----------------------------------------------------------------------
   map partner IDs to local indices; needed after every reneighboring
------------------------------------------------------------------------- */

void PairCSPH::refresh_partner_indices()
{
  const int nlocal = atom->nlocal;
  const tagint *tag = atom->tag;
  memory->grow(partner_offset, nlocal + 1, "pair:partner_offset");
  partner_offset[0] = 0;
  for (int j = 0; j < nlocal; j++)
    partner_offset[j + 1] = partner_offset[j] + fix_partners->npartner[j];
  if (partner_offset[nlocal] > maxindex) {
    maxindex = partner_offset[nlocal];
    memory->grow(partner_index, maxindex, "pair:partner_index");
  }
  for (int j = 0; j < nlocal; j++) {
    const int n = fix_partners->npartner[j];
    if (n == 0)
      error->one(FLERR,
                 "{}: atom {} has no reference partners: atoms created after the first "
                 "run are not part of the reference configuration",
                 command(), tag[j]);
    int *index = partner_index + partner_offset[j];
    for (int k = 0; k < n; k++) {
      const tagint id = fix_partners->partner[j][k];
      const int m = atom->map(id);
      if (m < 0)
        error->one(FLERR,
                   "{}: partner {} of atom {} is missing at step {}: it was deleted, or the "
                   "body deformed beyond the ghost cutoff {}; raise it with comm_modify cutoff",
                   command(), id, tag[j], update->ntimestep, comm->get_comm_cutoff());
      index[k] = domain->closest_image(j, m);
    }
  }
}

/* ---------------------------------------------------------------------- */

double PairCSPH::wave_crossing_time(int groupbit) const
{
  double **x = atom->x;
  const int *mask = atom->mask;
  const int *type = atom->type;
  double local_min = DBL_MAX;
  for (int j = 0; j < atom->nlocal; j++) {
    if (!(mask[j] & groupbit)) continue;
    const double density = atom->rmass[j] / atom->vfrac[j];
    const double speed = std::sqrt(force->ftm2v * materials[type[j]].wave_modulus() / density);
    const int *index = partner_indices(j);
    double spacing_sq = DBL_MAX;
    for (int k = 0; k < fix_partners->npartner[j]; k++) {
      const double *xk = x[index[k]];
      const double dx = xk[0] - x[j][0], dy = xk[1] - x[j][1], dz = xk[2] - x[j][2];
      spacing_sq = std::min(spacing_sq, dx * dx + dy * dy + dz * dz);
    }
    local_min = std::min(local_min, std::sqrt(spacing_sq) / speed);
  }
  double global_min = DBL_MAX;
  MPI_Allreduce(&local_min, &global_min, 1, MPI_DOUBLE, MPI_MIN, world);
  return global_min == DBL_MAX ? 0.0 : global_min;
}

/* ---------------------------------------------------------------------- */

void PairCSPH::grow_state()
{
  if (atom->nmax <= nmax_state) return;
  nmax_state = atom->nmax;
  memory->grow(defgrad, nmax_state, 9, "pair:defgrad");
  if (weights_per_partner() > 3) {
    memory->grow(fstd, nmax_state, 9, "pair:fstd");
    memory->grow(qsum, nmax_state, 9, "pair:qsum");
  }
  if (has_history()) memory->grow(volume_at_update, nmax_state, "pair:volume_at_update");
}

/* ---------------------------------------------------------------------- */

void PairCSPH::set_rho(int i, double J) const
{
  atom->rho[i] = atom->rmass[i] / (J * atom->vfrac[i]);
}

/* ---------------------------------------------------------------------- */

void PairCSPH::write_restart(FILE *fp)
{
  write_restart_settings(fp);
  for (int i = 1; i <= atom->ntypes; i++) {
    fwrite(&setflag[i][i], sizeof(int), 1, fp);
    if (!setflag[i][i]) continue;
    const int model = static_cast<int>(materials[i].model);
    fwrite(&model, sizeof(int), 1, fp);
    fwrite(&materials[i].kappa, sizeof(double), 1, fp);
    fwrite(&materials[i].mu, sizeof(double), 1, fp);
    fwrite(&support_radius[i], sizeof(double), 1, fp);
  }
}

/* ---------------------------------------------------------------------- */

void PairCSPH::read_restart(FILE *fp)
{
  read_restart_settings(fp);
  allocate();
  const int me = comm->me;
  for (int i = 1; i <= atom->ntypes; i++) {
    if (me == 0) utils::sfread(FLERR, &setflag[i][i], sizeof(int), 1, fp, nullptr, error);
    MPI_Bcast(&setflag[i][i], 1, MPI_INT, 0, world);
    if (!setflag[i][i]) continue;
    int model = 0;
    double values[3] = {0.0, 0.0, 0.0};
    if (me == 0) {
      utils::sfread(FLERR, &model, sizeof(int), 1, fp, nullptr, error);
      utils::sfread(FLERR, values, sizeof(double), 3, fp, nullptr, error);
    }
    MPI_Bcast(&model, 1, MPI_INT, 0, world);
    MPI_Bcast(values, 3, MPI_DOUBLE, 0, world);
    materials[i].model = static_cast<CSPH::MaterialModel>(model);
    materials[i].kappa = values[0];
    materials[i].mu = values[1];
    support_radius[i] = values[2];
  }
  for (int i = 1; i <= atom->ntypes; i++)
    for (int j = 1; j <= atom->ntypes; j++) setflag[i][j] = setflag[i][i] && setflag[j][j];
}

/* ---------------------------------------------------------------------- */

void PairCSPH::write_restart_settings(FILE *fp)
{
  int values[4] = {static_cast<int>(kernel.type()), active[0], active[1], active[2]};
  fwrite(values, sizeof(int), 4, fp);
}

/* ---------------------------------------------------------------------- */

void PairCSPH::read_restart_settings(FILE *fp)
{
  int values[4] = {0, 1, 1, 1};
  if (comm->me == 0) utils::sfread(FLERR, values, sizeof(int), 4, fp, nullptr, error);
  MPI_Bcast(values, 4, MPI_INT, 0, world);
  active = CSPH::ActiveDims(values[1], values[2], values[3]);
  kernel = CSPH::Kernel(static_cast<CSPH::KernelType>(values[0]), active.count());
}

/* ---------------------------------------------------------------------- */

double PairCSPH::memory_usage()
{
  double bytes = Pair::memory_usage();
  bytes += 9.0 * nmax_state * sizeof(double);
  if (fstd) bytes += 18.0 * nmax_state * sizeof(double);
  if (volume_at_update) bytes += (double) nmax_state * sizeof(double);
  bytes += (double) maxindex * sizeof(int) + (atom->nlocal + 1.0) * sizeof(int);
  return bytes;
}
