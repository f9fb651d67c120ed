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

// Member definitions of PairCSPHOMP (pair_csph_omp.h), for the .cpp files of the /omp styles:
// the force pass of pair_csph_force_pass.h on threads.

#ifndef LMP_PAIR_CSPH_FORCE_PASS_OMP_H
#define LMP_PAIR_CSPH_FORCE_PASS_OMP_H

#include "pair_csph_omp.h"

#include "pair_csph_force_pass.h"

#include "comm.h"
#include "error.h"
#include "timer.h"

#include "omp_compat.h"

#include <algorithm>
#include <vector>

namespace LAMMPS_NS {

// one thread's share of the pass: its force array, energy and virial
template <class Base> struct PairCSPHOMP<Base>::ThreadSink {
  ThreadSink(PairCSPHOMP *owner, ThrData *data, std::vector<double> &scratch) :
      pair(owner), thr(data), forces(data->get_f()), offsets(scratch)
  {
  }
  PairCSPHOMP *pair;
  ThrData *thr;
  double **forces;
  std::vector<double> &offsets;
  int inverted_atom = -1;
  double inverted_J = 0.0;

  // the whole particle energy to j (two exact halves)
  void energy(int j, double value)
  {
    pair->e_tally_thr(pair, j, j, pair->atom->nlocal, 1, value, 0.0, thr);
  }
  void virial(int j, int m, const CSPH::Vec3 &force, const CSPH::Vec3 &separation)
  {
    pair->ev_tally_xyz_thr(pair, j, m, pair->atom->nlocal, 1, 0.0, 0.0, force[0], force[1],
                           force[2], separation[0], separation[1], separation[2], thr);
  }
  // an error cannot leave a parallel region: the first inverted atom is reported after it
  void inverted(int j, double J)
  {
    if (inverted_atom >= 0) return;
    inverted_atom = j;
    inverted_J = J;
  }
};

/* ----------------------------------------------------------------------
   contiguous shares of the owned atoms of about equal cost, from a model of
   an atom's cost in the pass: its partners, plus the work of the particle
   itself, plus the return map of a plastic law (more for an atom that has
   yielded, where the flow goes on). Atoms are sorted in space and a plastic
   zone is local (an impact face, the material ahead of a tool), so equal
   counts of atoms leave one thread waiting. A share depends only on the
   state, so a run repeats itself exactly on the same number of threads.
   Without a plastic material the shares are equal counts.
------------------------------------------------------------------------- */

// the cost model, in units of one partner's gather and scatter (measured on the Taylor bar)
constexpr double PARTICLE_COST = 6.0, RETURN_MAP_COST = 12.0, FLOW_COST = 16.0;

template <class Base> void PairCSPHOMP<Base>::balance_threads(int nlocal, int nthreads)
{
  // an elastic body costs about the same per atom: the equal counts of OPENMP's loop_setup_thr,
  // without a walk over the atoms
  bool plastic = false;
  for (int type = 1; type <= this->atom->ntypes; type++)
    plastic = plastic || this->materials[type].plastic();
  thread_first.assign(nthreads + 1, nlocal);
  if (!plastic) {
    const int share = 1 + nlocal / nthreads;
    for (int tid = 0; tid < nthreads; tid++) thread_first[tid] = std::min(tid * share, nlocal);
    return;
  }
  std::vector<double> &cost = thread_cost;
  cost.resize(nlocal + 1);
  cost[0] = 0.0;
  const int *type = this->atom->type;
  const int plastic_at = this->partners->layout().plastic_values();
  for (int j = 0; j < nlocal; j++) {
    const CSPHStencil::Row row = this->partners->row(j);
    double own = 0.0;
    if (row.n > 0) {
      own = row.n + PARTICLE_COST;
      if (this->materials[type[j]].plastic())
        own += RETURN_MAP_COST +
            (CSPH::plastic_strain(this->partners->values(j) + plastic_at) > 0.0 ? FLOW_COST : 0.0);
    }
    cost[j + 1] = cost[j] + own;
  }
  thread_first[0] = 0;
  int j = 0;
  for (int tid = 1; tid < nthreads; tid++) {
    const double target = cost[nlocal] * tid / nthreads;
    while (j < nlocal && cost[j + 1] <= target) j++;
    thread_first[tid] = j;
  }
}

/* ----------------------------------------------------------------------
   owned atoms split over the threads (balance_threads); fix omp sums the
   force arrays, and reduce_thr the energy and the virial (f dot r included)
------------------------------------------------------------------------- */

template <class Base>
template <class Form>
void PairCSPHOMP<Base>::threaded_pass(const Form &form, int eflag, int vflag)
{
  const int nlocal = this->atom->nlocal;
  const int nall = nlocal + this->atom->nghost;
  const int nthreads = this->comm->nthreads;
  const bool hourglass = this->partners->layout().hourglass;
  thread_offsets.resize(nthreads);
  inverted_atom.assign(nthreads, -1);
  inverted_J.assign(nthreads, 0.0);
  balance_threads(nlocal, nthreads);

#if defined(_OPENMP)
#pragma omp parallel LMP_DEFAULT_NONE LMP_SHARED(form, eflag, vflag, nlocal, nall, nthreads, \
                                                 hourglass)
#endif
  {
#if defined(_OPENMP)
    const int tid = omp_get_thread_num();
#else
    const int tid = 0;
#endif
    const int from = thread_first[tid], to = thread_first[tid + 1];
    ThrData *thr = fix->get_thr(tid);
    thr->timer(Timer::START);
    ev_setup_thr(eflag, vflag, nall, this->eatom, this->vatom, nullptr, thr);
    ThreadSink sink(this, thr, thread_offsets[tid]);
    if (hourglass)
      this->template force_pass<Form, true>(form, eflag, from, to, sink);
    else
      this->template force_pass<Form, false>(form, eflag, from, to, sink);
    inverted_atom[tid] = sink.inverted_atom;
    inverted_J[tid] = sink.inverted_J;
    thr->timer(Timer::PAIR);
    reduce_thr(this, eflag, vflag, thr);
  }
  for (int tid = 0; tid < nthreads; tid++)
    if (inverted_atom[tid] >= 0) {
      typename Base::SerialSink report(this);
      report.inverted(inverted_atom[tid], inverted_J[tid]);
    }
}

}    // namespace LAMMPS_NS

#endif
