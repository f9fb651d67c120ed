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
#include "csph_hourglass.h"
#include "csph_material.h"
#include "csph_material_reader.h"
#include "csph_minimum_image.h"
#include "csph_stencil.h"
#include "csph_time_step.h"
#include "domain.h"
#include "error.h"
#include "fix_csph_partners.h"
#include "force.h"
#include "memory.h"
#include "modify.h"
#include "update.h"

#include <algorithm>
#include <cfloat>
#include <cmath>

using namespace LAMMPS_NS;

static const char *const PARTNER_FIX_ID = "CSPH_PARTNERS";

namespace {
// what the stencil needs to know of the pair style's particles
class PairClient : public CSPHStencilClient {
 public:
  explicit PairClient(PairCSPH &owner) : pair(owner) {}
  bool member(int i) const override { return pair.member(i); }
  double support(int j) const override { return pair.particle_support(j); }
  double hourglass_stiffness(int j) const override { return pair.hourglass_stiffness(j); }
  bool restricts_partners() const override { return pair.restricts_partners(); }
  bool bonded(int j, int k) const override { return pair.bonded(j, k); }

 private:
  PairCSPH &pair;
};
}    // namespace

/* ---------------------------------------------------------------------- */

PairCSPH::PairCSPH(LAMMPS *lmp) :
    Pair(lmp), kernel(new CSPH::Kernel), active(new CSPH::ActiveDims), materials(nullptr),
    support_radius(nullptr), hourglass(CSPH::DEFAULT_HOURGLASS),
    hourglass_yield(CSPH::DEFAULT_HOURGLASS_YIELD), fix_partners(nullptr), partners(nullptr),
    client(nullptr)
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
  delete[] materials;
  delete partners;
  delete client;
  delete kernel;
  delete active;
}

/* ----------------------------------------------------------------------
   the name of this style in messages, also as a sub-style of hybrid
------------------------------------------------------------------------- */

std::string PairCSPH::command() const
{
  const char *name = force->pair_match_ptr(const_cast<PairCSPH *>(this));
  return fmt::format("Pair style {}", name ? name : force->pair_style);
}

/* ----------------------------------------------------------------------
   whether pair_style hybrid has more than one csph sub-style: the first and
   the second match differ (pair_match returns a single match for both)
------------------------------------------------------------------------- */

// the body styles, not csph/contact
static const char *const BODY_STYLES = "^csph/[tu]lsph";

static bool several_csph_styles(Force *force)
{
  return force->pair_match(BODY_STYLES, 0, 1) != force->pair_match(BODY_STYLES, 0, 2);
}

/* ---------------------------------------------------------------------- */

PairCSPH *PairCSPH::instance(LAMMPS *lmp, const std::string &command)
{
  Force *force = lmp->force;
  auto *pair = dynamic_cast<PairCSPH *>(force->pair_match(BODY_STYLES, 0));
  if (pair) return pair;
  if (several_csph_styles(force))
    lmp->error->all(FLERR, Error::NOLASTLINE,
                    "{} supports one csph pair style, found several sub-styles of {}", command,
                    force->pair_style);
  lmp->error->all(FLERR, Error::NOLASTLINE,
                  "{} requires a csph pair style (alone or as a sub-style of pair_style hybrid)",
                  command);
  return nullptr;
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
  delete[] materials;
  materials = new CSPH::Material[n];
}

/* ---------------------------------------------------------------------- */

const CSPH::Material &PairCSPH::material(int type) const
{
  return materials[type];
}

bool PairCSPH::member(int i) const
{
  const int t = atom->type[i];
  return setflag[t][t] != 0;
}

/* ---------------------------------------------------------------------- */

bool PairCSPH::bonded(int i, int k) const
{
  const int ti = atom->type[i], tk = atom->type[k];
  if (!separate.empty() && separate[ti * (atom->ntypes + 1) + tk]) return false;
  if (reach.empty() || ti != tk || reach[ti] <= 0.0) return true;
  return initial_distance_squared(i, k) < reach[ti] * reach[ti];
}

double PairCSPH::initial_distance_squared(int i, int k) const
{
  double delta[3] = {atom->x0[k][0] - atom->x0[i][0], atom->x0[k][1] - atom->x0[i][1],
                     atom->x0[k][2] - atom->x0[i][2]};
  CSPH::minimum_image(domain, delta);
  return delta[0] * delta[0] + delta[1] * delta[1] + delta[2] * delta[2];
}

void PairCSPH::set_contact_bodies(const std::vector<char> &separate_types,
                                  const std::vector<double> &partner_reach)
{
  const auto positive = [](double value) {
    return value > 0.0;
  };
  const bool any_separate =
      std::find(separate_types.begin(), separate_types.end(), 1) != separate_types.end();
  separate = any_separate ? separate_types : std::vector<char>();
  const bool any_reach = std::any_of(partner_reach.begin(), partner_reach.end(), positive);
  reach = any_reach ? partner_reach : std::vector<double>();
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
  if (domain->dimension == 2 && (*active)[2])
    error->all(FLERR, "{}: z cannot be active in a 2d simulation", command());
  // one partner store per run: a second csph sub-style of hybrid would share it
  if (several_csph_styles(force))
    error->all(FLERR, "{}: pair_style hybrid supports one csph sub-style, found several",
               command());

  if (!fix_partners) {
    fix_partners = dynamic_cast<FixCSPHPartners *>(modify->get_fix_by_id(PARTNER_FIX_ID));
    if (!fix_partners)
      fix_partners = dynamic_cast<FixCSPHPartners *>(
          modify->add_fix(fmt::format("{} all CSPH/PARTNERS", PARTNER_FIX_ID)));
  }
  if (!partners) {
    client = new PairClient(*this);
    partners = new CSPHStencil(lmp, fix_partners, *kernel, *active, *client);
  }
  partners->set_layout(layout());
  set_hourglass_limits();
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

CSPHLayout PairCSPH::layout() const
{
  CSPHLayout rows;
  rows.hourglass = hourglass > 0.0;
  for (int type = 1; type <= atom->ntypes; type++)
    rows.plastic = rows.plastic || (setflag[type][type] && materials[type].plastic());
  return rows;
}

/* ---------------------------------------------------------------------- */

const double *PairCSPH::plastic_state(int i) const
{
  if (!materials[atom->type[i]].plastic()) return nullptr;
  return partners->values(i) + partners->layout().plastic_values();
}

/* ----------------------------------------------------------------------
   the stored gradient of the last force evaluation is F in the forms
   without a reference deformation
------------------------------------------------------------------------- */

void PairCSPH::deformation_gradient(int i, double *F) const
{
  const double *f = partners->values(i) + partners->layout().gradient_values();
  for (int c = 0; c < 9; c++) F[c] = f[c];
}

void PairCSPH::plastic_gradient(int i, double *F) const
{
  deformation_gradient(i, F);
}

void PairCSPH::forward_deformation()
{
  fix_partners->forward_values(partners->layout().gradient_values(), 9);
}

/* ---------------------------------------------------------------------- */

double PairCSPH::particle_support(int i) const
{
  return support_radius[atom->type[i]];
}

double PairCSPH::hourglass_stiffness(int j) const
{
  return hourglass * materials[atom->type[j]].hourglass_modulus();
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
    begin_reference();
    CSPHStencil::Source initial;
    initial.search = initial.fit = atom->x0;
    initial.minimum_image = true;
    initial.volumes = atom->vfrac;
    initial.rule = row_rule();
    partners->build(initial, command());
  }
}

/* ----------------------------------------------------------------------
   the modulus of the fastest wave, the hourglass energy's included
------------------------------------------------------------------------- */

double PairCSPH::stiffest_modulus(int type) const
{
  return CSPH::stiffest_modulus(materials[type], hourglass, active->count());
}

/* ---------------------------------------------------------------------- */

double PairCSPH::wave_crossing_time(int groupbit) const
{
  double **x = atom->x;
  const int *mask = atom->mask;
  const int *type = atom->type;
  double local_min = DBL_MAX;
  for (int j = 0; j < atom->nlocal; j++) {
    if (!(mask[j] & groupbit) || !member(j)) continue;
    const double density = atom->rmass[j] / atom->vfrac[j];
    const CSPHStencil::Row row = partners->row(j);
    double spacing_sq = DBL_MAX;
    for (int k = 0; k < row.n; k++) {
      const double *xk = x[row.index[k]];
      const double dx = xk[0] - x[j][0], dy = xk[1] - x[j][1], dz = xk[2] - x[j][2];
      spacing_sq = std::min(spacing_sq, dx * dx + dy * dy + dz * dz);
    }
    const double spacing = std::max(std::sqrt(spacing_sq), continuum_spacing(j));
    local_min = std::min(
        local_min, CSPH::crossing_time(spacing, stiffest_modulus(type[j]), density, force->ftm2v));
  }
  double global_min = DBL_MAX;
  MPI_Allreduce(&local_min, &global_min, 1, MPI_DOUBLE, MPI_MIN, world);
  return global_min == DBL_MAX ? 0.0 : global_min;
}

/* ----------------------------------------------------------------------
   the spacing of a plastic particle's stencil as its fitted deformation
   gradient compresses it: the reference spacing V0^(1/d) times the smallest
   principal stretch of F. The pass's stiffness comes from the reference
   weights and the tangent of P(F), not from the distance of a pair: in
   plastic flow, where the hourglass energy is limited, partners come closer
   than F says without stiffening the pass. 0 for an elastic particle, and
   for a body with held directions in a box of more (its volumes then have
   the box's dimension, not the body's).
------------------------------------------------------------------------- */

double PairCSPH::continuum_spacing(int j) const
{
  if (!materials[atom->type[j]].plastic() || active->count() != domain->dimension) return 0.0;
  double F[9];
  deformation_gradient(j, F);
  const CSPH::Mat3 gradient = CSPH::ConstMapRow(F);
  return std::pow(atom->vfrac[j], 1.0 / active->count()) * CSPH::smallest_stretch(gradient);
}

/* ---------------------------------------------------------------------- */

double PairCSPH::memory_usage()
{
  double bytes = Pair::memory_usage();
  if (partners) bytes += partners->memory_usage();
  return bytes;
}
