/* -*- c++ -*- ----------------------------------------------------------
   CSPH package for LAMMPS: corrected smoothed particle hydrodynamics for solids.
   This file is LAMMPS-independent numerics; see src/CSPH/README.
------------------------------------------------------------------------- */

#ifndef CSPH_HESSIAN_H
#define CSPH_HESSIAN_H

#include "csph_correction.h"

#include <vector>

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

// H phi_k(x_j) h without forming the matrix (see kernel_hessian)
inline Vec3 kernel_hessian_times(const Kernel &kernel, const Vec3 &d, double support, const Vec3 &h)
{
  const double r = d.norm();
  if (r <= 0.0) return Vec3::Zero();
  const Vec3 n = d / r;
  const double tangential = kernel.deriv(r, support) / r;
  return (kernel.deriv2(r, support) - tangential) * n.dot(h) * n + tangential * h;
}

// Linearly corrected Hessian weights at particle j (Vidal, Bonet & Huerta 2007) in difference
// form: Hhat_jk = V_k [H phi_k(x_j) - A_j . (x_k - x_j)] for partners k != j, with the third-order
// A_j fixed so that sum_k Hhat_jk (x) (x_k - x_j) = 0; the self weight is -sum_k Hhat_jk, so that
// the Hessian sum_k psi_k Hhat_jk vanishes for linear psi and is exact on quadratics wherever
// the kernel quadrature is. M_j = sum_k V_k (x_k - x_j)(x_k - x_j)^T is unweighted. offsets
// must be projected onto the active directions; the kernel Hessian is kept on the active block.
// This gives the weights applied to a vector, out_k = Hhat_jk h, which is all the stabilised
// gradient needs: with H_k h in place of H_k, T_e = sum_k V_k H_k d_e becomes the columns of
// T h, and A_d h the columns of T h M^-1. Returns the reciprocal condition number of M_j.
inline double corrected_hessian_times(const Kernel &kernel, double support,
                                      const ActiveDims &active, int npartner, const Vec3 *offsets,
                                      const double *volumes, const Vec3 &h, Vec3 *out)
{
  const Kernel at = kernel.at_support(support);
  const Vec3 keep = active.project(Vec3::Ones());
  const Vec3 h_active = h.cwiseProduct(keep);
  Mat3 moment = Mat3::Zero();
  Mat3 third_h = Mat3::Zero();    // column e: sum_k V_k (H_k h) d_e
  for (int k = 0; k < npartner; ++k) {
    out[k] =
        volumes[k] * kernel_hessian_times(at, offsets[k], support, h_active).cwiseProduct(keep);
    moment.noalias() += volumes[k] * offsets[k] * offsets[k].transpose();
    third_h.noalias() += out[k] * offsets[k].transpose();
  }
  const double scale = moment.norm() / std::sqrt(double(active.count()));
  if (!(scale > 0.0)) return 0.0;
  moment += scale * active.held_identity();
  const double rcond = reciprocal_condition(moment);
  if (rcond <= 0.0) return 0.0;
  const Mat3 correction = third_h * moment.inverse();    // column d: A_d h
  for (int k = 0; k < npartner; ++k) out[k] -= volumes[k] * (correction * offsets[k]);
  return rcond;
}

// The corrected Hessian weights as matrices, column c being Hhat_jk e_c
inline double corrected_hessian_weights(const Kernel &kernel, double support,
                                        const ActiveDims &active, int npartner, const Vec3 *offsets,
                                        const double *volumes, Mat3 *weights)
{
  std::vector<Vec3> column(npartner);
  double rcond = 0.0;
  for (int c = 0; c < 3; c++) {
    rcond = corrected_hessian_times(kernel, support, active, npartner, offsets, volumes,
                                    Vec3::Unit(c), column.data());
    if (rcond <= 0.0) return 0.0;
    for (int k = 0; k < npartner; ++k) weights[k].col(c) = column[k];
  }
  return rcond;
}

// Weights of the eta-stabilised incremental gradient for one particle j, from its corrected
// gradient weights g_jk, the corrected Hessian weights applied to the stabilisation vector,
// Hhat_jk h (k != j), and h: w_jk = g_jk + eta Hhat_jk h and s_jk = g_jk . h. Self weights are
// minus the sums.
struct StabilisedWeights {
  Vec3 w;
  double s;
};

inline StabilisedWeights stabilised_weights(const Vec3 &gradient, const Vec3 &hessian_times_h,
                                            const Vec3 &h, double eta)
{
  return {gradient + eta * hessian_times_h, gradient.dot(h)};
}

}    // namespace CSPH

#endif
