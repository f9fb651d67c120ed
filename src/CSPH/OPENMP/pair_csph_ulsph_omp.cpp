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

#include "pair_csph_ulsph_omp.h"

#include "pair_csph_force_pass_omp.h"

#include "comm.h"
#include "error.h"

namespace LAMMPS_NS {
template class PairCSPHOMP<PairCSPHULSPH>;
}    // namespace LAMMPS_NS

using namespace LAMMPS_NS;

/* ---------------------------------------------------------------------- */

void PairCSPHULSPHOMP::init_style()
{
  PairCSPHULSPH::init_style();
  if (stabilisation_eta() > 0.0 && comm->me == 0)
    error->warning(FLERR,
                   "{}: the passes of the eta stabilisation run on one thread (only the other "
                   "forms split the force pass over threads)",
                   command());
}
