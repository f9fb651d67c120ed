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

// The serial force passes of the CSPH pair styles (pair_csph_force_pass.h).

#include "pair_csph_force_pass.h"

#include "error.h"
#include "update.h"

using namespace LAMMPS_NS;
using CSPH::Vec3;

/* ----------------------------------------------------------------------
   the whole process's share: atom->f, the pair's energy and virial
------------------------------------------------------------------------- */

void PairCSPH::SerialSink::energy(int j, double value)
{
  if (pair->eflag_global) pair->eng_vdwl += value;
  if (pair->eflag_atom) pair->eatom[j] += value;
}

void PairCSPH::SerialSink::virial(int j, int m, const Vec3 &force, const Vec3 &separation)
{
  pair->ev_tally_xyz(j, m, pair->atom->nlocal, 1, 0.0, 0.0, force[0], force[1], force[2],
                     separation[0], separation[1], separation[2]);
}

void PairCSPH::SerialSink::inverted(int j, double J)
{
  pair->error->one(FLERR,
                   "{}: atom {} is inverted or undefined (J = {}) at step {}: reduce the time "
                   "step or the loading",
                   pair->command(), pair->atom->tag[j], J, pair->update->ntimestep);
}

/* ----------------------------------------------------------------------
   the threadable forms on one thread, with the virial from f dot r
------------------------------------------------------------------------- */

void PairCSPH::run_pass(const CSPHTotalForm &form, int eflag, int)
{
  serial_pass(form, eflag);
  if (vflag_fdotr) virial_fdotr_compute();
}

void PairCSPH::run_pass(const CSPHHistoryForm &form, int eflag, int)
{
  serial_pass(form, eflag);
  if (vflag_fdotr) virial_fdotr_compute();
}

void PairCSPH::run_pass(const CSPHConvectedForm &form, int eflag, int)
{
  serial_pass(form, eflag);
  if (vflag_fdotr) virial_fdotr_compute();
}

/* ---------------------------------------------------------------------- */

void PairCSPH::scatter_stress(int j, const double *stress)
{
  SerialSink sink(this);
  scatter<false>(j, partners->row(j), stress, CSPHLayout::GRADIENT, nullptr, 1.0, sink);
}
