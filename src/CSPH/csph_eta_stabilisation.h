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

#ifndef LMP_CSPH_ETA_STABILISATION_H
#define LMP_CSPH_ETA_STABILISATION_H

#include "csph_stencil.h"
#include "csph_stencil_row.h"

namespace LAMMPS_NS {

// The eta stabilisation of Vidal, Bonet & Huerta (2007): the incremental gradient
//   f_j = sum_k d_k w_jk - eta sum_k s_jk (fstd_k - fstd_j),  w_jk = g_jk + eta Hhat_jk h,
//   s_jk = g_jk . h,
// with the corrected Hessian Hhat and a vector h, and the forces that are minus its energy
// gradient: the stress scattered with w_jk, and -eta sum_l Q_l g_li with Q_l = sum_j s_jl S_j.
// Owns its per-atom state (fstd, the standard incremental gradient, and Q, both 9 values per
// owned and ghost atom); the pair style forwards its communication here.
class CSPHEtaStabilisation : protected Pointers {
 public:
  CSPHEtaStabilisation(class LAMMPS *, const CSPH::Kernel &, const CSPH::ActiveDims &);
  ~CSPHEtaStabilisation() override;

  double eta;          // stabilisation parameter
  double hscale;       // h = hscale * support/2 per active direction
  bool local_frame;    // h in each particle's reference partner frame, turned with F_r

  // at a rebuild: the weights w_jk (3) and s_jk (1) of owned atom j into the planes at `at` of
  // its row (planes of `capacity` values); history is its F_r (row-major)
  void weights(int j, const CSPHBuiltRow &, double *row, int capacity, int at,
               const double *history, const std::string &command);

  // per step, before the force pass: fstd of the owned atoms (and their ghosts, through
  // pair->forward_comm), and Q set to zero
  void standard_gradients(class Pair *, const CSPHStencil &);
  // -eta sum_k s_jk (fstd_k - fstd_j) into f_j
  void correct_gradient(int j, const CSPHStencil::Row &, int at, CSPH::Mat3 &f) const;
  // Q_k += s_jk S_j for the partners k of owned atom j, Q_j += s_jj S_j
  void accumulate(int j, const CSPHStencil::Row &, int at, const CSPH::Mat3 &stress);
  // complete Q of owned atom l (after the reverse communication)
  const double *sum(int l) const { return qsum[l]; }

  int pack_forward_comm(int, const int *, double *) const;
  void unpack_forward_comm(int, int, const double *);
  int pack_reverse_comm(int, int, double *) const;
  void unpack_reverse_comm(int, const int *, const double *);
  double memory_usage() const;

 private:
  const CSPH::Kernel &kernel;
  const CSPH::ActiveDims &active;
  double **fstd;
  double **qsum;
  int nmax;
  std::vector<CSPH::Vec3> hessian_scratch, frame_scratch;

  void grow();
  CSPH::Vec3 stabilisation_vector(int j, const CSPHBuiltRow &, const double *history,
                                  const std::string &command);
};

}    // namespace LAMMPS_NS

#endif
