/* -*- c++ -*- ----------------------------------------------------------
   CSPH package for LAMMPS: corrected smoothed particle hydrodynamics for solids.
   This file is LAMMPS-independent numerics; see src/CSPH/README.
------------------------------------------------------------------------- */

#ifndef CSPH_HESSIAN_H
#define CSPH_HESSIAN_H

#include "csph_correction.h"

namespace CSPH {

// Hessian of phi_k(x) = W(|x - x_k|) at x = x_j, given the offset d = x_k - x_j:
//   W'' n n^T + (W'/r) (I - n n^T),  n = d / r
inline Mat3 kernel_hessian(const Kernel &kernel, const Vec3 &d, double support)
{
  const double r = d.norm();
  if (r <= 0.0) return Mat3::Zero();
  const Vec3 n = d / r;
  const Mat3 nn = n * n.transpose();
  return kernel.deriv2(r, support) * nn + (kernel.deriv(r, support) / r) * (Mat3::Identity() - nn);
}

// Linearly corrected Hessian weights at particle j (Vidal, Bonet & Huerta 2007) in difference
// form: Hhat_jk = V_k [H phi_k(x_j) - A_j . (x_k - x_j)] for partners k != j, with the third-order
// A_j fixed so that sum_k Hhat_jk (x) (x_k - x_j) = 0; the self weight is -sum_k Hhat_jk, so that
// the Hessian sum_k psi_k Hhat_jk vanishes for linear psi and is exact on quadratics wherever
// the kernel quadrature is. M_j = sum_k V_k (x_k - x_j)(x_k - x_j)^T is unweighted. offsets
// must be projected onto the active directions. Returns the reciprocal condition number of M_j.
inline double corrected_hessian_weights(const Kernel &kernel, double support,
                                        const ActiveDims &active, int npartner, const Vec3 *offsets,
                                        const double *volumes, Mat3 *weights)
{
  // the kernel Hessian has tangential terms in held directions too: keep the active block only
  const Mat3 keep = Mat3::Identity() - active.held_identity();
  Mat3 moment = Mat3::Zero();
  // third-order sum T_bce = sum_k V_k H_bc d_e, kept as three matrices T_e = sum_k V_k H d_e
  Mat3 third[3] = {Mat3::Zero(), Mat3::Zero(), Mat3::Zero()};
  for (int k = 0; k < npartner; ++k) {
    weights[k] = volumes[k] * (keep * kernel_hessian(kernel, offsets[k], support) * keep);
    moment.noalias() += volumes[k] * offsets[k] * offsets[k].transpose();
    for (int e = 0; e < 3; e++) third[e] += offsets[k][e] * weights[k];
  }
  const double scale = moment.norm() / std::sqrt(double(active.count()));
  if (!(scale > 0.0)) return 0.0;
  moment += scale * active.held_identity();
  const double rcond = reciprocal_condition(moment);
  if (rcond <= 0.0) return 0.0;
  const Mat3 inverse = moment.inverse();
  // A_bcd = sum_e T_bce (M^-1)_ed
  Mat3 A[3];
  for (int d = 0; d < 3; d++) {
    A[d] = Mat3::Zero();
    for (int e = 0; e < 3; e++) A[d] += inverse(e, d) * third[e];
  }
  for (int k = 0; k < npartner; ++k) {
    Mat3 correction = Mat3::Zero();
    for (int d = 0; d < 3; d++) correction += offsets[k][d] * A[d];
    weights[k] -= volumes[k] * correction;
  }
  return rcond;
}

// Weights of the eta-stabilised incremental gradient for one particle j, from its corrected
// gradient weights g_jk and corrected Hessian weights Hhat_jk (k != j) and the stabilisation
// vector h: w_jk = g_jk + eta Hhat_jk h and s_jk = g_jk . h. Self weights are minus the sums.
struct StabilisedWeights {
  Vec3 w;
  double s;
};

inline StabilisedWeights stabilised_weights(const Vec3 &gradient, const Mat3 &hessian,
                                            const Vec3 &h, double eta)
{
  return {gradient + eta * (hessian * h), gradient.dot(h)};
}

}    // namespace CSPH

#endif
