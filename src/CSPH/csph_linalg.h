/* -*- c++ -*- ----------------------------------------------------------
   CSPH package for LAMMPS: corrected smoothed particle hydrodynamics for solids.
   This file is LAMMPS-independent numerics; see src/CSPH/README.
------------------------------------------------------------------------- */

#ifndef CSPH_LINALG_H
#define CSPH_LINALG_H

#include <Eigen/Dense>

#include <algorithm>
#include <cmath>

namespace CSPH {

using Vec3 = Eigen::Vector3d;
using Mat3 = Eigen::Matrix3d;
// per-atom 3x3 tensors are stored row-major in LAMMPS arrays of 9 doubles
using RowMajor3 = Eigen::Matrix<double, 3, 3, Eigen::RowMajor>;
// views of such a tensor
using MapRow = Eigen::Map<RowMajor3>;
using ConstMapRow = Eigen::Map<const RowMajor3>;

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

// largest principal log-stretch max_i |ln lambda_i| of a deformation gradient A (the
// eigenvalues of A^T A are lambda_i^2); the held block of A is the identity and adds 0
inline double largest_log_stretch(const Mat3 &A)
{
  const Eigen::SelfAdjointEigenSolver<Mat3> solver((A.transpose() * A).eval(),
                                                   Eigen::EigenvaluesOnly);
  const Vec3 squares = solver.eigenvalues();
  if (!(squares.minCoeff() > 0.0)) return HUGE_VAL;
  return 0.5 *
      std::max(std::abs(std::log(squares.minCoeff())), std::abs(std::log(squares.maxCoeff())));
}

// smallest principal stretch min_i lambda_i of A (the eigenvalues of C = A^T A are
// lambda_i^2), from the trigonometric closed form of the eigenvalues of a symmetric 3x3 matrix:
// a fraction of the cost of an iterative solver; accurate to 1e-13 of tr C, and to about 1e-8
// where two stretches nearly coincide (the arc cosine near +-1): enough for a time step
inline double smallest_stretch(const Mat3 &A)
{
  const Mat3 C = A.transpose() * A;
  const double mean = C.trace() / 3.0;
  const double off = C(0, 1) * C(0, 1) + C(0, 2) * C(0, 2) + C(1, 2) * C(1, 2);
  const Mat3 shifted = C - mean * Mat3::Identity();
  const double spread = std::sqrt((shifted.diagonal().squaredNorm() + 2.0 * off) / 6.0);
  if (!(spread > 1.0e-14 * mean)) return std::sqrt(std::max(mean, 0.0));
  const double half_det = 0.5 * (shifted / spread).determinant();
  const double angle = std::acos(std::min(1.0, std::max(-1.0, half_det))) / 3.0;
  const double smallest = mean + 2.0 * spread * std::cos(angle + 2.0943951023931955);
  return std::sqrt(std::max(smallest, 0.0));
}

// whether max_i |ln lambda_i| of A exceeds `limit` (> 0); the eigenvalues lambda_i^2 of C = A^T A
// lie within |C - I| (Frobenius) of 1, so a small |C - I| decides without solving for them
inline bool log_stretch_exceeds(const Mat3 &A, double limit)
{
  const Mat3 C = A.transpose() * A;
  if ((C - Mat3::Identity()).norm() < 1.0 - std::exp(-2.0 * limit)) return false;
  return largest_log_stretch(A) > limit;
}

}    // namespace CSPH

#endif
