/* -*- c++ -*- ----------------------------------------------------------
   CSPH package for LAMMPS: corrected smoothed particle hydrodynamics for solids.
   This file is LAMMPS-independent numerics; see src/CSPH/README.
------------------------------------------------------------------------- */

// The rebuild of one particle's row in the convected form of the updated Lagrangian.
//
// The row keeps, per partner k, a rest offset R_k in the current reference and a scalar weight
// w_k; its gradient weights G_k = M^-1 w_k R_k, M = sum_k w_k R_k R_k^T, make the incremental
// gradient f = sum_k d_k G_k^T the w-weighted least-squares fit of the current offsets d_k to
// the R_k (csph_correction.h). At a rebuild:
//  1. a partner that stays keeps its weight and its rest offset pushed forward by the affine
//     part of the motion, R_k <- f R_k: what the fit did not explain, d_k - f R_k, is carried
//     to the new reference instead of being forgiven, so the hourglass energy still sees it;
//  2. a new partner starts at its current offset with the kernel weight of its distance, and
//     so at rest;
//  3. the new fit of the current offsets is not the identity once partners come or go (or
//     the weights are renewed): its affine part A is absorbed into the rest offsets,
//     R_k <- A R_k, and the refit of the current offsets is exactly I. The deformation
//     gradient and the stress are then continuous across the rebuild: a rebuild changes the
//     strain energy by nothing, whatever the stencil.
// Weights follow the geometry only when the stencil has strained past a threshold since they
// were renewed (then w_k from |R_k|, the affine part of the offsets): a weight that followed
// every change of the offsets would, with a non-affine field, move the fit at every rebuild,
// and the lagged weights feed back on the motion (measured: the plate gains energy).

#ifndef CSPH_CONVECTED_H
#define CSPH_CONVECTED_H

#include "csph_correction.h"

#include <utility>

namespace CSPH {

// the w-weighted least-squares fit of offsets to the rest offsets R_k with given scalar weights:
// G_k = M^-1 w_k R_k (the held block of M padded as in least_squares_gradient)
inline GradientFit weighted_fit(const ActiveDims &active, int n, const Vec3 *rest,
                                const double *weights, Vec3 *gradients)
{
  GradientFit fit;
  for (int k = 0; k < n; ++k) {
    gradients[k] = weights[k] * rest[k];
    fit.moment.noalias() += gradients[k] * rest[k].transpose();
  }
  return correct_fit(active, n, gradients, fit);
}

// f = sum_k d_k G_k^T, the identity in the held directions
inline Mat3 fitted_gradient(const ActiveDims &active, int n, const Vec3 *offsets,
                            const Vec3 *gradients)
{
  Mat3 f = active.held_identity();
  for (int k = 0; k < n; ++k) f.noalias() += offsets[k] * gradients[k].transpose();
  return f;
}

// Step 3: the affine part A of the fit of the current offsets d_k to the rest offsets R_k is
// taken into them, R_k <- A R_k, and the gradient weights refitted, so that
// sum_k d_k G_k^T = I. Returns the fit; `absorbed` gets A.
inline GradientFit absorb_affine_part(const ActiveDims &active, int n, const Vec3 *offsets,
                                      const double *weights, Vec3 *rest, Vec3 *gradients,
                                      Mat3 &absorbed)
{
  GradientFit fit = weighted_fit(active, n, rest, weights, gradients);
  absorbed = Mat3::Identity();
  if (fit.rcond <= 0.0) return fit;
  absorbed = fitted_gradient(active, n, offsets, gradients);
  for (int k = 0; k < n; ++k) rest[k] = absorbed * rest[k];
  return weighted_fit(active, n, rest, weights, gradients);
}

// sum_k w_k |d_k - R_k|^2: the quadratic hourglass energy of a row whose fit is I, over c / 2
inline double residual_squares(int n, const Vec3 *offsets, const double *weights, const Vec3 *rest)
{
  double sum = 0.0;
  for (int k = 0; k < n; ++k) sum += weights[k] * (offsets[k] - rest[k]).squaredNorm();
  return sum;
}

// A flowing material forgets the arrangement of its particles: after the absorption (f = I) the
// residuals d_k - R_k are scaled by `keep` in [0, 1], R_k <- d_k - keep (d_k - R_k), and the
// affine part of the new fit absorbed again. Returns sum_k w_k |d_k - R_k|^2 before (first) and
// after (second), so that the caller can count the hourglass energy released.
inline std::pair<double, double> forget_residuals(const ActiveDims &active, int n,
                                                  const Vec3 *offsets, const double *weights,
                                                  double keep, Vec3 *rest, Vec3 *gradients,
                                                  GradientFit &fit, Mat3 &absorbed)
{
  const double before = residual_squares(n, offsets, weights, rest);
  for (int k = 0; k < n; ++k) rest[k] = offsets[k] - keep * (offsets[k] - rest[k]);
  Mat3 again;
  fit = absorb_affine_part(active, n, offsets, weights, rest, gradients, again);
  absorbed = again * absorbed;
  return {before, residual_squares(n, offsets, weights, rest)};
}

// With its residuals a flowing material forgets the weights of its partners, w_k <- keep w_k +
// (1 - keep) w0_k, with w0_k (`renewed`) the kernel weights of their distances now: a weight set
// when its partner joined does not follow the arrangement that the flow makes, and the lagged
// weights let a sheared J2 layer compact while every J stays 1 (examples/simple_shear: 7.6 % of
// its height at a shear of 6 with lagged weights, 1.0 % with forgotten ones). Returns false and
// leaves the weights where the blended fit would be ill-conditioned (reciprocal condition below
// `rcond_accept`: at an impact the renewed weights can rest on a few close partners). `scratch`
// holds n values; `gradients` are overwritten.
inline bool forget_weights(const ActiveDims &active, int n, const Vec3 *rest, const double *renewed,
                           double keep, double rcond_accept, double *weights, double *scratch,
                           Vec3 *gradients)
{
  for (int k = 0; k < n; ++k) scratch[k] = keep * weights[k] + (1.0 - keep) * renewed[k];
  if (weighted_fit(active, n, rest, scratch, gradients).rcond < rcond_accept) return false;
  for (int k = 0; k < n; ++k) weights[k] = scratch[k];
  return true;
}

// the kernel weight w = V (-W'(r) / r) of a partner of volume V at kernel distance r
inline double kernel_weight(const Kernel &at_support, double support, double distance,
                            double volume)
{
  return distance > 0.0 ? volume * (-at_support.deriv(distance, support) / distance) : 0.0;
}

}    // namespace CSPH

#endif
