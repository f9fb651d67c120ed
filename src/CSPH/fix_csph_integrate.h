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
FixStyle(csph/integrate,FixCSPHIntegrate);
// clang-format on
#else

#ifndef LMP_FIX_CSPH_INTEGRATE_H
#define LMP_FIX_CSPH_INTEGRATE_H

#include "fix.h"

namespace LAMMPS_NS {

// Explicit velocity-Verlet (leap-frog positions) update of CSPH particles in the active
// directions of the CSPH pair style; held directions stay exactly at rest.
class FixCSPHIntegrate : public Fix {
 public:
  FixCSPHIntegrate(class LAMMPS *, int, char **);
  int setmask() override;
  void init() override;
  void setup(int) override;
  void initial_integrate(int) override;
  void final_integrate() override;
  void reset_dt() override;

 protected:
  double dtv, dtf;
  bool moving[3];
  virtual void kick();
  virtual void drift();
};

}    // namespace LAMMPS_NS

#endif
#endif
