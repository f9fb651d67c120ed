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

#include "pair_csph_tlsph.h"

#include "csph_stencil.h"
#include "neighbor.h"
#include "pair_csph_force_pass.h"

using namespace LAMMPS_NS;

/* ---------------------------------------------------------------------- */

PairCSPHTLSPH::PairCSPHTLSPH(LAMMPS *lmp) : PairCSPH(lmp) {}

/* ---------------------------------------------------------------------- */

void PairCSPHTLSPH::compute(int eflag, int vflag)
{
  ev_init(eflag, vflag);
  if (neighbor->ago == 0) partners->refresh_indices(command());
  run_pass(CSPHTotalForm(), eflag, vflag);
}
