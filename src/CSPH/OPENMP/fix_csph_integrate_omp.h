/* -*- c++ -*- ----------------------------------------------------------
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

#ifdef FIX_CLASS
// clang-format off
FixStyle(csph/integrate/omp,FixCSPHIntegrateOMP);
// clang-format on
#else

#ifndef LMP_FIX_CSPH_INTEGRATE_OMP_H
#define LMP_FIX_CSPH_INTEGRATE_OMP_H

#include "fix_csph_integrate.h"

namespace LAMMPS_NS {

// fix csph/integrate with its per-particle loops on OpenMP threads; each particle's update is
// independent, so the results are bitwise those of the serial fix
class FixCSPHIntegrateOMP : public FixCSPHIntegrate {
 public:
  FixCSPHIntegrateOMP(class LAMMPS *lmp, int narg, char **arg) : FixCSPHIntegrate(lmp, narg, arg) {}

 protected:
  void kick() override;
  void drift() override;
};

}    // namespace LAMMPS_NS

#endif
#endif
