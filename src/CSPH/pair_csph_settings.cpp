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

// The settings of the CSPH pair styles: pair_style keywords, pair_coeff materials and supports,
// and the hourglass limits that follow from both.

#include "pair_csph.h"

#include "atom.h"
#include "csph_hourglass.h"
#include "csph_kernel.h"
#include "csph_linalg.h"
#include "csph_material.h"
#include "csph_material_reader.h"
#include "domain.h"
#include "error.h"
#include "fix_csph_partners.h"
#include "force.h"

#include <algorithm>
#include <cmath>

using namespace LAMMPS_NS;

/* ----------------------------------------------------------------------
   pair_style csph/... [kernel cubic|wendland] [active x|y|z|xy|xz|yz|xyz]
                       [hourglass alpha] [hourglass/yield beta]
                       [keywords of the derived style]
------------------------------------------------------------------------- */

void PairCSPH::settings(int narg, char **arg)
{
  auto type = CSPH::KernelType::CUBIC_SPLINE;
  const bool three_d = domain->dimension == 3;
  bool flags[3] = {true, true, three_d};
  hourglass = CSPH::DEFAULT_HOURGLASS;
  hourglass_yield = default_hourglass_yield();
  settings_given.clear();
  for (int iarg = 0; iarg < narg; iarg += 2) {
    const std::string key = arg[iarg];
    settings_given.push_back(key);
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
      parse_active(value, iarg + 1, flags);
    } else if (key == "hourglass") {
      hourglass = utils::numeric(FLERR, value, false, lmp);
      if (!std::isfinite(hourglass) || hourglass < 0.0)
        error->all(FLERR, iarg + 1, "{}: hourglass must be >= 0 and finite (0: off), got {}",
                   command(), value);
    } else if (key == "hourglass/yield") {
      hourglass_yield = value == "none" ? 0.0 : utils::numeric(FLERR, value, false, lmp);
      if (!std::isfinite(hourglass_yield) || hourglass_yield < 0.0 ||
          (hourglass_yield == 0.0 && value != "none"))
        error->all(FLERR, iarg + 1,
                   "{}: hourglass/yield must be a fraction of the yield stress > 0 or none (no "
                   "limit), got {}",
                   command(), value);
    } else if (!parse_setting(key, value, iarg)) {
      error->all(FLERR, iarg, "{}: unknown keyword {}; expected {}", command(), key,
                 setting_keywords());
    }
  }
  *active = CSPH::ActiveDims(flags[0], flags[1], flags[2]);
  *kernel = CSPH::Kernel(type, active->count());
  // weights built with other settings are stale: rebuild them at the next run
  if (fix_partners) fix_partners->mark_stale();
}

/* ---------------------------------------------------------------------- */

double PairCSPH::default_hourglass_yield() const
{
  return CSPH::DEFAULT_HOURGLASS_YIELD;
}

/* ---------------------------------------------------------------------- */

bool PairCSPH::given(const std::string &keyword) const
{
  return std::find(settings_given.begin(), settings_given.end(), keyword) != settings_given.end();
}

/* ---------------------------------------------------------------------- */

void PairCSPH::parse_active(const std::string &value, int iarg, bool flags[3])
{
  const bool three_d = domain->dimension == 3;
  bool valid =
      !value.empty() && value.find_first_not_of(three_d ? "xyz" : "xy") == std::string::npos;
  for (int d = 0; d < 3; d++) {
    flags[d] = value.find("xyz"[d]) != std::string::npos;
    if (std::count(value.begin(), value.end(), "xyz"[d]) > 1) valid = false;
  }
  if (!valid)
    error->all(FLERR, iarg, "{}: invalid active directions {}; expected {}", command(), value,
               three_d ? "x, y, z, xy, xz, yz or xyz" : "x, y or xy (2d simulation)");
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

/* ----------------------------------------------------------------------
   the non-affine strain at which the penalty's stress alpha G e reaches
   hourglass_yield times the yield stress of a plastic type
------------------------------------------------------------------------- */

void PairCSPH::set_hourglass_limits()
{
  hourglass_limit.assign(atom->ntypes + 1, 0.0);
  for (int t = 1; t <= atom->ntypes; t++) {
    const CSPH::Material &law = materials[t];
    const double stiffness = hourglass * law.hourglass_modulus();
    if (setflag[t][t] && law.plastic() && hourglass_yield > 0.0 && stiffness > 0.0)
      hourglass_limit[t] = hourglass_yield * law.yield / stiffness;
  }
}

/* ---------------------------------------------------------------------- */

std::string PairCSPH::settings_text() const
{
  const std::string axes =
      std::string((*active)[0] ? "x" : "") + ((*active)[1] ? "y" : "") + ((*active)[2] ? "z" : "");
  const bool wendland = kernel->type() == CSPH::KernelType::WENDLAND_C2;
  return fmt::format("kernel {} active {} hourglass {} hourglass/yield {}",
                     wendland ? "wendland" : "cubic", axes, hourglass,
                     hourglass_yield > 0.0 ? fmt::format("{}", hourglass_yield) : "none");
}
