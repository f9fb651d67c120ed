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
FixStyle(CSPH/PARTNERS,FixCSPHPartners);
// clang-format on
#else

#ifndef LMP_FIX_CSPH_PARTNERS_H
#define LMP_FIX_CSPH_PARTNERS_H

#include "fix.h"

namespace LAMMPS_NS {

// Internal store of each particle's reference-configuration partners (by atom ID) and their
// precomputed corrected-gradient weights. Created by the CSPH pair styles; carries the data
// through migration and restart. It knows nothing about kernels: the pair style fills it.
class FixCSPHPartners : public Fix {
 public:
  FixCSPHPartners(class LAMMPS *, int, char **);
  ~FixCSPHPartners() override;
  int setmask() override;

  // weights per partner, and whether each atom carries a reference deformation gradient F_r
  // (updated Lagrangian); changing either discards the stored partners
  void configure(int weights_per_partner, bool with_history);
  int weights_per_partner() const { return nweight; }
  void reserve(int);
  void reset_history(int);    // F_r = I
  void mark_built() { built = 1; }
  void mark_stale() { built = 0; }
  bool is_built() const { return built != 0; }
  int capacity() const { return maxpartner; }

  int *npartner;       // partners of each owned atom
  tagint **partner;    // their atom IDs, ascending
  double **weight;     // nweight weights per partner
  double **history;    // F_r per atom, row-major, if configured (else nullptr)

  void grow_arrays(int) override;
  void copy_arrays(int, int, int) override;
  void set_arrays(int) override;
  int pack_exchange(int, double *) override;
  int unpack_exchange(int, double *) override;
  void write_restart(FILE *) override;
  void restart(char *) override;
  int pack_restart(int, double *) override;
  void unpack_restart(int, int) override;
  int size_restart(int) override;
  int maxsize_restart() override;
  double memory_usage() override;

 private:
  int built;
  int maxpartner;
  int nweight;
  int with_history;
  void update_exchange_size();
  int pack_record(int, double *);
  int unpack_record(int, const double *);
  void reallocate(int, int);
};

}    // namespace LAMMPS_NS

#endif
#endif
