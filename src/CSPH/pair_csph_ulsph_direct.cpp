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

#include "pair_csph_ulsph_direct.h"

#include "atom.h"
#include "memory.h"
#include "neighbor.h"
#include "pair_csph_force_pass.h"

using namespace LAMMPS_NS;
using CSPH::ConstMapRow;
using CSPH::MapRow;
using CSPH::Mat3;

// the largest principal log-stretch since its last rebuild past which a particle's row is
// rebuilt: ln 2, partner spacings doubled or halved
static constexpr double DEFAULT_DISTORTION = 0.6931471805599453;

/* ---------------------------------------------------------------------- */

CSPHULDirect::CSPHULDirect(LAMMPS *lmp, PairCSPH &owner) :
    CSPHULForm(lmp, owner), distortion(DEFAULT_DISTORTION), metric(nullptr), distorted(nullptr),
    nmax(0)
{
}

CSPHULDirect::~CSPHULDirect()
{
  memory->destroy(metric);
  memory->destroy(distorted);
}

/* ---------------------------------------------------------------------- */

bool CSPHULDirect::parse(const std::string &key, const std::string &value, int iarg)
{
  if (key != "distortion") return false;
  distortion = nonnegative(key, value, iarg);
  return true;
}

std::string CSPHULDirect::settings_text() const
{
  return fmt::format("distortion {}", distortion);
}

void CSPHULDirect::write_settings(FILE *fp) const
{
  fwrite(&distortion, sizeof(double), 1, fp);
}

void CSPHULDirect::read_settings(FILE *fp)
{
  read_values(fp, &distortion, 1);
}

/* ---------------------------------------------------------------------- */

void CSPHULDirect::declare(CSPHLayout &rows) const
{
  rows.form_values = 9;
}

double CSPHULDirect::list_margin() const
{
  return neighbor->skin;
}

/* ----------------------------------------------------------------------
   the first reference is the configuration x0: metric I
------------------------------------------------------------------------- */

void CSPHULDirect::begin_reference()
{
  CSPHStencil &partners = pair.stencil();
  const int at = partners.layout().form_state();
  for (int i = 0; i < atom->nlocal; i++) MapRow(partners.values(i) + at).setIdentity();
}

/* ---------------------------------------------------------------------- */

void CSPHULDirect::compute(int eflag, int vflag)
{
  pair.run_pass(CSPHTotalForm(), eflag, vflag);
}

/* ----------------------------------------------------------------------
   the rows of the particles whose stencil has strained past `distortion`
   since their last rebuild are rebuilt among the current neighbours, with
   kernel distances |m X_jk| in the smoothed metric m of their deformation
   and F still fitted to the initial offsets X_jk; the deformation gradients
   are those of the last force evaluation, one step old, stored with the
   particles (so the same on any number of processes and in a run continued
   from a restart file, whose setup evaluates them at the positions of that
   step)
------------------------------------------------------------------------- */

CSPHULForm::Rebuilt CSPHULDirect::rebuild()
{
  if (atom->nmax > nmax) {
    nmax = atom->nmax;
    memory->grow(metric, nmax, 9, "pair:metric");
    memory->grow(distorted, nmax, "pair:distorted");
  }
  Rebuilt counts;
  bigint local = mark_distorted(), total = 0;
  MPI_Allreduce(&local, &total, 1, MPI_LMP_BIGINT, MPI_SUM, world);
  if (total == 0) return counts;
  pair.PairCSPH::forward_deformation();
  smoothed_metrics();
  CSPHStencil::Source current;
  current.search = atom->x;
  current.fit = atom->x0;
  current.minimum_image = true;
  current.volumes = atom->vfrac;
  current.metric = metric;
  current.list = candidates();
  current.only = distorted;
  CSPHStencil &partners = pair.stencil();
  local = partners.build(current, pair.command());
  MPI_Allreduce(&local, &counts.kept, 1, MPI_LMP_BIGINT, MPI_SUM, world);
  const int at = partners.layout().form_state();
  for (int j = 0; j < atom->nlocal; j++)
    if (distorted[j]) MapRow(partners.values(j) + at) = ConstMapRow(metric[j]).inverse();
  counts.rows = total - counts.kept;
  return counts;
}

/* ----------------------------------------------------------------------
   marks the members whose largest principal log-stretch since their last
   rebuild, max |ln lambda| of A = F m^-1, exceeds `distortion`
------------------------------------------------------------------------- */

int CSPHULDirect::mark_distorted()
{
  const CSPHStencil &partners = pair.stencil();
  const CSPHLayout &rows = partners.layout();
  int count = 0;
  for (int j = 0; j < atom->nlocal; j++) {
    distorted[j] = 0;
    if (partners.count(j) == 0) continue;
    const double *values = partners.values(j);
    const Mat3 A =
        ConstMapRow(values + rows.gradient_values()) * ConstMapRow(values + rows.form_state());
    if (distortion == 0.0 || CSPH::log_stretch_exceeds(A, distortion)) {
      distorted[j] = 1;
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

void CSPHULDirect::smoothed_metrics()
{
  const CSPHStencil &partners = pair.stencil();
  const int at = partners.layout().gradient_values();
  for (int j = 0; j < atom->nlocal; j++) {
    if (!distorted[j]) continue;
    const CSPHStencil::Row row = partners.row(j);
    Mat3 mean = Mat3::Zero();
    for (int k = 0; k < row.n; k++) mean += ConstMapRow(partners.values(row.index[k]) + at);
    MapRow{metric[j]} = 0.5 * (ConstMapRow(partners.values(j) + at) + mean / row.n);
  }
}

/* ---------------------------------------------------------------------- */

double CSPHULDirect::memory_usage() const
{
  return 10.0 * nmax * sizeof(double);
}
