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
PairStyle(csph/tlsph/omp,PairCSPHTLSPHOMP);
// clang-format on
#else

#ifndef LMP_PAIR_CSPH_TLSPH_OMP_H
#define LMP_PAIR_CSPH_TLSPH_OMP_H

#include "pair_csph_omp.h"
#include "pair_csph_tlsph.h"

namespace LAMMPS_NS {

// total Lagrangian CSPH with the force pass on OpenMP threads (pair_csph_omp.h)
class PairCSPHTLSPHOMP : public PairCSPHOMP<PairCSPHTLSPH> {
 public:
  PairCSPHTLSPHOMP(class LAMMPS *lmp) : PairCSPHOMP<PairCSPHTLSPH>(lmp) {}
};

}    // namespace LAMMPS_NS

#endif
#endif
