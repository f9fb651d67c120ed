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

#ifdef FIX_CLASS
// clang-format off
FixStyle(csph/dt,FixCSPHDt);
// clang-format on
#else

#ifndef LMP_FIX_CSPH_DT_H
#define LMP_FIX_CSPH_DT_H

#include "fix.h"

namespace LAMMPS_NS {

// Sets the time step to C times the smallest partner distance over the small-strain wave
// speed, at the start of each run and optionally every N steps.
class FixCSPHDt : public Fix {
 public:
  FixCSPHDt(class LAMMPS *, int, char **);
  int setmask() override;
  void init() override;
  void setup(int) override;
  void end_of_step() override;
  double compute_scalar() override;

 private:
  double courant;
  class PairCSPH *pair;
  const class PairCSPHContact *contact;    // nullptr without pair_style csph/contact
  double stable_dt() const;
  void apply(double);
};

}    // namespace LAMMPS_NS

#endif
#endif
