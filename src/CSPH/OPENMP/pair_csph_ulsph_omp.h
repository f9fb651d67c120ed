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

#ifdef PAIR_CLASS
// clang-format off
PairStyle(csph/ulsph/omp,PairCSPHULSPHOMP);
// clang-format on
#else

#ifndef LMP_PAIR_CSPH_ULSPH_OMP_H
#define LMP_PAIR_CSPH_ULSPH_OMP_H

#include "pair_csph_omp.h"
#include "pair_csph_ulsph.h"

namespace LAMMPS_NS {

// updated Lagrangian CSPH with the force pass on OpenMP threads (pair_csph_omp.h); the passes
// of the paper's eta form stay on one thread, which init_style() says
class PairCSPHULSPHOMP : public PairCSPHOMP<PairCSPHULSPH> {
 public:
  PairCSPHULSPHOMP(class LAMMPS *lmp) : PairCSPHOMP<PairCSPHULSPH>(lmp) {}
  void init_style() override;
};

}    // namespace LAMMPS_NS

#endif
#endif
