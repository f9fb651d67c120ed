/* -*- c++ -*- ----------------------------------------------------------
   CSPH package for LAMMPS: corrected smoothed particle hydrodynamics for solids.
   This file is LAMMPS-independent numerics; see src/CSPH/README.
------------------------------------------------------------------------- */

#ifndef CSPH_CORRECTION_H
#define CSPH_CORRECTION_H

#include "csph_kernel.h"
#include "csph_linalg.h"

#include <algorithm>
#include <cmath>
#include <vector>

namespace CSPH {

// gradient with respect to x of W(|x - x_k|) at x = x_j, given the offset d = x_k - x_j
inline Vec3 kernel_gradient(const Kernel &kernel, const Vec3 &d, double support)
{
  const double r = d.norm();
  if (r <= 0.0) return Vec3::Zero();
  return (-kernel.deriv(r, support) / r) * d;
}

// The corrected gradient of particle j as a weighted least-squares fit. With the scalar weights
//   w_k = V_k (-W'(rho_k) / rho_k) >= 0,   rho_k the kernel distance of partner k,
// and the fit offsets D_k (projected onto the active directions), the gradient weights
//   G_k = M^-1 w_k D_k,   M = sum_k w_k D_k D_k^T,
// make F = sum_k d_k G_k^T the w-weighted least-squares fit of offsets d_k to D_k: exact for every
// linear field, also at free surfaces and corners. The self weight -sum_k G_k is implied by that
// difference form (see self_weight()). With rho_k = |D_k| this is the Bonet-Kulasegaram gradient
// G_k = V_k L grad phi_k; the updated Lagrangian takes rho_k in a deformed metric.
struct GradientFit {
  double rcond = 0.0;            // reciprocal condition of M on the active directions, 0: singular
  Mat3 moment = Mat3::Zero();    // M, zero on the held directions
};

// completes a fit whose moment M and uncorrected weights w_k D_k are summed: G_k = M^-1 w_k D_k.
// The held block gets the rms singular value of the active one: it then changes neither the
// inverse on the active directions nor the condition number
inline GradientFit correct_fit(const ActiveDims &active, int n, Vec3 *gradients, GradientFit fit)
{
  const double scale = fit.moment.norm() / std::sqrt(double(active.count()));
  if (!(scale > 0.0)) return fit;
  const Mat3 padded = fit.moment + scale * active.held_identity();
  fit.rcond = reciprocal_condition(padded);
  if (fit.rcond <= 0.0) return fit;
  const Mat3 correction = padded.inverse();
  for (int k = 0; k < n; ++k) gradients[k] = correction * gradients[k];
  return fit;
}

inline GradientFit least_squares_gradient(const Kernel &kernel, double support,
                                          const ActiveDims &active, int npartner,
                                          const double *distances, const Vec3 *fit_offsets,
                                          const double *volumes, Vec3 *gradients,
                                          double *scalar_weights = nullptr)
{
  const Kernel at = kernel.at_support(support);
  GradientFit fit;
  for (int k = 0; k < npartner; ++k) {
    const double r = distances[k];
    // this order of operations keeps the total Lagrangian weights of earlier versions bitwise
    const double radial = r > 0.0 ? -at.deriv(r, support) / r : 0.0;
    if (scalar_weights) scalar_weights[k] = volumes[k] * radial;
    gradients[k] = volumes[k] * (radial * fit_offsets[k]);
    fit.moment.noalias() += gradients[k] * fit_offsets[k].transpose();
  }
  return correct_fit(active, npartner, gradients, fit);
}

// The Bonet-Kulasegaram gradient in one configuration: kernel distances |offsets[k]|, offsets
// x_k - x_j projected onto the active directions. Returns the reciprocal condition number of
// the correction matrix (independent of the units of the volumes); the weights are
// meaningless when it is near 0.
inline double corrected_gradient_weights(const Kernel &kernel, double support,
                                         const ActiveDims &active, int npartner,
                                         const Vec3 *offsets, const double *volumes, Vec3 *weights)
{
  std::vector<double> distances(npartner);
  for (int k = 0; k < npartner; ++k) distances[k] = offsets[k].norm();
  return least_squares_gradient(kernel, support, active, npartner, distances.data(), offsets,
                                volumes, weights)
      .rcond;
}

inline Vec3 self_weight(int npartner, const Vec3 *weights)
{
  Vec3 sum = Vec3::Zero();
  for (int k = 0; k < npartner; ++k) sum -= weights[k];
  return sum;
}

// Linear kernel correction C(x) = alpha (1 + beta . (x - x_i)) of the kernel at a point x, from
// the offsets d_i = x - x_i of all particles in its support (the particle at x included, d = 0):
// sum_i V_i C phi_i(x) u_i reproduces constant and linear u exactly.
struct KernelCorrection {
  double alpha;
  Vec3 beta;
  double rcond;
  double weight(const Vec3 &d, double kernel_value) const
  {
    return alpha * (1.0 + beta.dot(d)) * kernel_value;
  }
};

inline KernelCorrection kernel_correction(const Kernel &kernel, double support,
                                          const ActiveDims &active, int n, const Vec3 *offsets,
                                          const double *volumes)
{
  Mat3 moment = active.held_identity() * std::pow(support, 2);
  Vec3 first = Vec3::Zero();
  for (int i = 0; i < n; ++i) {
    const double vw = volumes[i] * kernel.value(offsets[i].norm(), support);
    moment.noalias() += vw * offsets[i] * offsets[i].transpose();
    first -= vw * offsets[i];
  }
  KernelCorrection kc{0.0, Vec3::Zero(), reciprocal_condition(moment)};
  if (kc.rcond <= 0.0) return kc;
  kc.beta = moment.inverse() * first;
  double sum = 0.0;
  for (int i = 0; i < n; ++i)
    sum += volumes[i] * (1.0 + kc.beta.dot(offsets[i])) * kernel.value(offsets[i].norm(), support);
  kc.alpha = 1.0 / sum;
  return kc;
}

}    // namespace CSPH

#endif
