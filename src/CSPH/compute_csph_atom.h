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

#ifdef COMPUTE_CLASS
// clang-format off
ComputeStyle(csph/atom,ComputeCSPHAtom);
// clang-format on
#else

#ifndef LMP_COMPUTE_CSPH_ATOM_H
#define LMP_COMPUTE_CSPH_ATOM_H

#include "compute.h"

namespace LAMMPS_NS {

class ComputeCSPHAtom : public Compute {
 public:
  ComputeCSPHAtom(class LAMMPS *, int, char **);
  ~ComputeCSPHAtom() override;
  void init() override;
  void compute_peratom() override;
  double memory_usage() override;

 private:
  enum Quantity {
    JACOBIAN,
    DEFGRAD,
    STRESS,
    VONMISES,
    ENERGY,
    PLASTIC_STRAIN,
    PLASTIC_WORK,
    PARTNERS,
    NONAFFINE,
    HOURGLASS,
    OVERLAP
  };
  std::vector<Quantity> quantities;
  int ncolumns, nmax;
  bool midpoints;    // the hourglass indicator needs F of the ghost atoms
  double **values;
  class PairCSPH *pair;
  class PairCSPHContact *contact;    // for the overlap
  void fill(int, double *) const;
  double nonaffine(int, bool midpoint) const;
};

}    // namespace LAMMPS_NS

#endif
#endif
