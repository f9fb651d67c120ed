/* -*- c++ -*- ----------------------------------------------------------
   CSPH package for LAMMPS: corrected smoothed particle hydrodynamics for solids.
   This file is LAMMPS-independent numerics; see src/CSPH/README.
------------------------------------------------------------------------- */

#ifndef CSPH_CORRECTION_H
#define CSPH_CORRECTION_H

#include "csph_kernel.h"

#include <Eigen/Dense>

#include <algorithm>
#include <cmath>

namespace CSPH {

using Vec3 = Eigen::Vector3d;
using Mat3 = Eigen::Matrix3d;
// per-atom 3x3 tensors are stored row-major in LAMMPS arrays of 9 doubles
using RowMajor3 = Eigen::Matrix<double, 3, 3, Eigen::RowMajor>;

// The directions in which a body deforms. 1-D and 2-D problems are run in LAMMPS's 3-D (or 2-D)
// box with the remaining directions held rigid: offsets are projected onto the active
// directions and the deformation gradient is the identity in the others.
class ActiveDims {
 public:
  explicit ActiveDims(bool x = true, bool y = true, bool z = true) : flags{x, y, z} {}

  bool operator[](int d) const { return flags[d]; }
  int count() const { return int(flags[0]) + int(flags[1]) + int(flags[2]); }
  Vec3 project(const Vec3 &v) const
  {
    return {flags[0] ? v[0] : 0.0, flags[1] ? v[1] : 0.0, flags[2] ? v[2] : 0.0};
  }
  // identity on the held directions, zero on the active ones
  Mat3 held_identity() const { return Vec3(!flags[0], !flags[1], !flags[2]).asDiagonal(); }

 private:
  bool flags[3];
};

// gradient with respect to x of W(|x - x_k|) at x = x_j, given the offset d = x_k - x_j
inline Vec3 kernel_gradient(const Kernel &kernel, const Vec3 &d, double support)
{
  const double r = d.norm();
  if (r <= 0.0) return Vec3::Zero();
  return (-kernel.deriv(r, support) / r) * d;
}

// Reciprocal condition number in the Frobenius norm, 3 / (|m| |m^-1|): 1 for a multiple of the
// identity, between 1/kappa_2 and 3/kappa_2 otherwise, and like 1/kappa_2 invariant to
// rotations and to the scale of m, at a fraction of the cost of an SVD. m^-1 comes from a
// pivoted LU factorisation, which is backward stable: a cofactor inverse of a nearly singular
// m can have a small norm. 0 if m is singular or not finite.
inline double reciprocal_condition(const Mat3 &m)
{
  const double size = m.norm();
  if (!(size > 0.0) || !std::isfinite(size)) return 0.0;
  const double rcond = 3.0 / (size * Eigen::PartialPivLU<Mat3>(m).inverse().norm());
  return std::isfinite(rcond) ? std::min(rcond, 1.0) : 0.0;
}

// Bonet-Kulasegaram corrected gradient at particle j with partners k != j:
//   G_jk = V_k L_j grad phi_k(x_j),  L_j = [sum_k V_k grad phi_k(x_j) (x) (x_k - x_j)]^-1,
// so that sum_k (u_k - u_j) G_jk is exact for linear u, also at free surfaces and corners.
// The self weight G_jj = -sum_k G_jk is implied by that difference form (see self_weight()).
// offsets[k] = x_k - x_j must already be projected onto the active directions.
// Returns the reciprocal condition number of the correction matrix on the active directions
// (independent of the units of the volumes); the weights are meaningless when it is near 0.
inline double corrected_gradient_weights(const Kernel &kernel, double support,
                                         const ActiveDims &active, int npartner,
                                         const Vec3 *offsets, const double *volumes, Vec3 *weights)
{
  const Kernel at = kernel.at_support(support);
  Mat3 moment = Mat3::Zero();
  for (int k = 0; k < npartner; ++k) {
    weights[k] = volumes[k] * kernel_gradient(at, offsets[k], support);
    moment.noalias() += weights[k] * offsets[k].transpose();
  }
  // the held block gets the rms singular value of the active one: it then changes neither
  // the inverse on the active directions nor the condition number
  const double scale = moment.norm() / std::sqrt(double(active.count()));
  if (!(scale > 0.0)) return 0.0;
  moment += scale * active.held_identity();
  const double rcond = reciprocal_condition(moment);
  if (rcond <= 0.0) return 0.0;
  const Mat3 correction = moment.inverse();
  for (int k = 0; k < npartner; ++k) weights[k] = correction * weights[k];
  return rcond;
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
