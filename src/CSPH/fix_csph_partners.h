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

// Internal store of each particle's partners (by atom ID), their weights and a block of values
// per particle. Created by the CSPH pair styles; carries the data through migration and
// restart. The weights of a particle are planes: weight w of partner k is at w * capacity() +
// k, so that a pass over the partners reads each weight from one contiguous array. It knows
// nothing about what the numbers mean: CSPHStencil and the forms (through CSPHLayout) define
// them. Records for migration and restart list each partner's ID and weights together; the
// values of ghost atoms are filled by forward_values() when a reader needs them.
class FixCSPHPartners : public Fix {
 public:
  FixCSPHPartners(class LAMMPS *, int, char **);
  ~FixCSPHPartners() override;
  int setmask() override;

  // weights per partner and values per particle; changing either discards the stored partners
  void configure(int weights_per_partner, int values_per_atom);
  int weights_per_partner() const { return nweight; }
  int values_per_atom() const { return nvalue; }
  void reserve(int);
  int capacity() const { return maxpartner; }
  void mark_built() { built = 1; }
  void mark_stale() { built = 0; }
  bool is_built() const { return built != 0; }

  int count(int i) const { return npartner[i]; }
  const tagint *ids(int i) const { return partner[i]; }
  const double *weights(int i) const { return weight[i]; }
  const double *values(int i) const { return value ? value[i] : nullptr; }
  double *values(int i) { return value ? value[i] : nullptr; }
  // replaces the partners of owned atom i; returns its row of weights to fill
  double *set_partners(int i, int n, const tagint *ids);
  // values first .. first+count-1 of the owned atoms to their ghosts
  void forward_values(int first, int count);

  void grow_arrays(int) override;
  void copy_arrays(int, int, int) override;
  void set_arrays(int) override;
  int pack_forward_comm(int, int *, double *, int, int *) override;
  void unpack_forward_comm(int, int, double *) override;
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
  int *npartner;       // partners of each owned atom
  tagint **partner;    // their atom IDs, ascending
  double **weight;     // nweight planes of maxpartner values per atom
  double **value;      // nvalue values per atom
  int built;
  int maxpartner;
  int nweight;
  int nvalue;
  int comm_first, comm_count;    // the block of values of a forward communication
  void update_exchange_size();
  int pack_record(int, double *);
  int unpack_record(int, const double *);
  void reallocate(int, int);
};

}    // namespace LAMMPS_NS

#endif
#endif
