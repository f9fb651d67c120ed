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

#ifndef LMP_CSPH_MINIMUM_IMAGE_H
#define LMP_CSPH_MINIMUM_IMAGE_H

#include "domain.h"

namespace CSPH {

// Domain::minimum_image takes its caller's file name as a std::string, a heap allocation per
// call; in the loops over partners the inline check leaves out the calls that change nothing
inline void minimum_image(const LAMMPS_NS::Domain *domain, double *delta)
{
  if (domain->triclinic || domain->minimum_image_check(delta[0], delta[1], delta[2]))
    domain->minimum_image(FLERR, delta);
}

}    // namespace CSPH

#endif
