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

#include "atom_vec_csph.h"

#include "atom.h"
#include "citeme.h"
#include "error.h"

using namespace LAMMPS_NS;

static const char cite_csph_package[] =
    "CSPH package: https://doi.org/10.1002/nme.1859\n\n"
    "@Article{Vidal07,\n"
    " author = {Y. Vidal and J. Bonet and A. Huerta},\n"
    " title = {Stabilized Updated {L}agrangian Corrected {SPH} for Explicit Dynamic Problems},\n"
    " journal = {Int.\\ J.\\ Numer.\\ Meth.\\ Engng.},\n"
    " year =    2007,\n"
    " volume =  69,\n"
    " pages =   {2687--2710}\n"
    "}\n\n";

// indices of the per-atom properties this style offers to compute property/atom
enum { VOLUME0, VOLUME, DENSITY0, DENSITY, X0, Y0, Z0 };

/* ----------------------------------------------------------------------
   per particle: mass (rmass), reference volume (vfrac), reference position
   (x0) and current mass density (rho); the current volume is rmass/rho
------------------------------------------------------------------------- */

AtomVecCSPH::AtomVecCSPH(LAMMPS *lmp) :
    AtomVec(lmp), rmass(nullptr), vfrac(nullptr), rho(nullptr), x0(nullptr), stored_mass(0.0)
{
  if (lmp->citeme) lmp->citeme->add(cite_csph_package);

  molecular = Atom::ATOMIC;
  mass_type = PER_ATOM;

  atom->rmass_flag = 1;
  atom->vfrac_flag = 1;
  atom->x0_flag = 1;
  atom->rho_flag = 1;

  // partners are stored by atom ID, so an atom map is always needed
  if (atom->map_user == Atom::MAP_NONE) atom->map_style = Atom::MAP_YES;

  fields_grow = {"rmass", "vfrac", "x0", "rho"};
  fields_copy = {"rmass", "vfrac", "x0", "rho"};
  fields_border = {"rmass", "vfrac", "x0"};
  fields_border_vel = {"rmass", "vfrac", "x0"};
  fields_exchange = {"rmass", "vfrac", "x0", "rho"};
  fields_restart = {"rmass", "vfrac", "x0", "rho"};
  fields_create = {"rmass", "vfrac", "x0", "rho"};
  fields_data_atom = {"id", "type", "vfrac", "rmass", "x", "x0"};
  fields_data_vel = {"id", "v"};

  setup_fields();
}

/* ---------------------------------------------------------------------- */

void AtomVecCSPH::process_args(int narg, char **arg)
{
  if (narg > 0) error->all(FLERR, 1, "Atom style csph takes no arguments, got {}", arg[0]);
}

/* ---------------------------------------------------------------------- */

void AtomVecCSPH::grow_pointers()
{
  rmass = atom->rmass;
  vfrac = atom->vfrac;
  x0 = atom->x0;
  rho = atom->rho;
}

/* ----------------------------------------------------------------------
   created atoms sit in their reference position with unit volume and mass
------------------------------------------------------------------------- */

void AtomVecCSPH::create_atom_post(int ilocal)
{
  vfrac[ilocal] = 1.0;
  rmass[ilocal] = 1.0;
  rho[ilocal] = 1.0;
  for (int d = 0; d < 3; d++) x0[ilocal][d] = atom->x[ilocal][d];
}

/* ----------------------------------------------------------------------
   the Atoms section gives the reference density in the rmass column
------------------------------------------------------------------------- */

void AtomVecCSPH::data_atom_post(int ilocal)
{
  const double density = rmass[ilocal];
  if (!(vfrac[ilocal] > 0.0))
    error->one(FLERR, "Invalid volume {} of atom {} in Atoms section of data file: must be > 0",
               vfrac[ilocal], atom->tag[ilocal]);
  if (!(density > 0.0))
    error->one(FLERR, "Invalid density {} of atom {} in Atoms section of data file: must be > 0",
               density, atom->tag[ilocal]);
  rmass[ilocal] = density * vfrac[ilocal];
  rho[ilocal] = density;
}

/* ---------------------------------------------------------------------- */

void AtomVecCSPH::pack_data_pre(int ilocal)
{
  stored_mass = rmass[ilocal];
  rmass[ilocal] /= vfrac[ilocal];
}

/* ---------------------------------------------------------------------- */

void AtomVecCSPH::pack_data_post(int ilocal)
{
  rmass[ilocal] = stored_mass;
}

/* ---------------------------------------------------------------------- */

int AtomVecCSPH::property_atom(const std::string &name)
{
  if (name == "volume0") return VOLUME0;
  if (name == "volume") return VOLUME;
  if (name == "density0") return DENSITY0;
  if (name == "density") return DENSITY;
  if (name == "x0") return X0;
  if (name == "y0") return Y0;
  if (name == "z0") return Z0;
  return -1;
}

/* ---------------------------------------------------------------------- */

void AtomVecCSPH::pack_property_atom(int index, double *buf, int nvalues, int groupbit)
{
  const int *mask = atom->mask;
  const int nlocal = atom->nlocal;
  for (int i = 0, n = 0; i < nlocal; i++, n += nvalues) {
    if (!(mask[i] & groupbit)) {
      buf[n] = 0.0;
      continue;
    }
    switch (index) {
      case VOLUME0:
        buf[n] = vfrac[i];
        break;
      case VOLUME:
        buf[n] = rmass[i] / rho[i];
        break;
      case DENSITY0:
        buf[n] = rmass[i] / vfrac[i];
        break;
      case DENSITY:
        buf[n] = rho[i];
        break;
      default:
        buf[n] = x0[i][index - X0];
        break;
    }
  }
}
