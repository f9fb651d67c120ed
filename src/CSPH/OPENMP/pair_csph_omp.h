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

// The OpenMP variant of a CSPH pair style: the force pass of every form but the paper's eta form
// (total Lagrangian; the direct, incremental and convected updated Lagrangian) split over
// threads by owned atom, each thread scattering into its own force array (OPENMP's ThrData),
// reduced by fix omp. Stencil builds, reference updates and the passes of the eta form stay
// serial (they write atom->f, which is thread 0's array). The member definitions are in
// pair_csph_force_pass_omp.h. Not a style header.

#ifndef LMP_PAIR_CSPH_OMP_H
#define LMP_PAIR_CSPH_OMP_H

#include "pair_csph.h"
#include "suffix.h"
#include "thr_omp.h"

#include <vector>

namespace LAMMPS_NS {

template <class Base> class PairCSPHOMP : public Base, public ThrOMP {
 public:
  explicit PairCSPHOMP(class LAMMPS *lmp) : Base(lmp), ThrOMP(lmp, THR_PAIR)
  {
    this->suffix_flag |= Suffix::OMP;
    this->respa_enable = 0;
  }
  double memory_usage() override { return Base::memory_usage() + memory_usage_thr(); }
  void run_pass(const CSPHTotalForm &form, int eflag, int vflag) override
  {
    threaded_pass(form, eflag, vflag);
  }
  void run_pass(const CSPHHistoryForm &form, int eflag, int vflag) override
  {
    threaded_pass(form, eflag, vflag);
  }
  void run_pass(const CSPHConvectedForm &form, int eflag, int vflag) override
  {
    threaded_pass(form, eflag, vflag);
  }

 private:
  struct ThreadSink;
  template <class Form> void threaded_pass(const Form &, int eflag, int vflag);
  void balance_threads(int nlocal, int nthreads);
  // per thread: the first owned atom of its contiguous share (and nlocal at the end)
  std::vector<int> thread_first;
  std::vector<double> thread_cost;    // prefix sums of the cost model, kept between steps
  // per thread: partner offsets kept between steps, the first inverted atom and its J
  std::vector<std::vector<double>> thread_offsets;
  std::vector<int> inverted_atom;
  std::vector<double> inverted_J;
};

}    // namespace LAMMPS_NS

#endif
