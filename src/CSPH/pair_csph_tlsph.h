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

#ifdef PAIR_CLASS
// clang-format off
PairStyle(csph/tlsph,PairCSPHTLSPH);
// clang-format on
#else

#ifndef LMP_PAIR_CSPH_TLSPH_H
#define LMP_PAIR_CSPH_TLSPH_H

#include "pair_csph.h"

namespace LAMMPS_NS {

// Total Lagrangian CSPH: corrected gradients built once in the reference configuration,
// F_j = sum_k (x_k - x_j) (x) G_jk and internal forces T_i = sum_j V0_j P(F_j) G_ji, with the
// variational hourglass energy of csph_hourglass.h unless "hourglass 0".
class PairCSPHTLSPH : public PairCSPH {
 public:
  PairCSPHTLSPH(class LAMMPS *);
  void compute(int, int) override;
};

}    // namespace LAMMPS_NS

#endif
#endif
