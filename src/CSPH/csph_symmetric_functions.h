/* -*- c++ -*- ----------------------------------------------------------
   CSPH package for LAMMPS: corrected smoothed particle hydrodynamics for solids.
   This file is LAMMPS-independent numerics; see src/CSPH/README.
------------------------------------------------------------------------- */

// The logarithm of a symmetric positive definite 3x3 tensor and the exponential of a symmetric
// one, for the logarithmic strains of plasticity (csph_plasticity.h). An eigen-decomposition
// costs several times a particle's whole force pass; the elastic strain of a metal or a clay
// is a fraction of a per cent, so the tensors that plasticity takes the logarithm of are close
// to a multiple of the identity, where a short power series is exact to round-off. The series
// is summed until its remainder is below the unit round-off; far from the identity (a large
// elastic stretch) the functions fall back to the spectral decomposition.

#ifndef CSPH_SYMMETRIC_FUNCTIONS_H
#define CSPH_SYMMETRIC_FUNCTIONS_H

#include "csph_linalg.h"

#include <cmath>

namespace CSPH {

namespace detail {

  constexpr double UNIT_ROUNDOFF = 1.1102230246251565e-16;    // 2^-53

  inline Mat3 symmetric_part(const Mat3 &m)
  {
    return 0.5 * (m + m.transpose());
  }

  // f(s) = axes f(lambda) axes^T
  template <typename Function> Mat3 spectral(const Mat3 &s, Function f)
  {
    const Eigen::SelfAdjointEigenSolver<Mat3> principal(s);
    Vec3 values;
    for (int a = 0; a < 3; a++) values[a] = f(principal.eigenvalues()[a]);
    const Mat3 &axes = principal.eigenvectors();
    return axes * values.asDiagonal() * axes.transpose();
  }

  // sum of coefficient[n] X^n for n <= terms, as a I + b X + c X^2: by Cayley-Hamilton,
  // X^3 = I1 X^2 - I2 X + I3 I, so each further power costs a few scalar operations instead of
  // a matrix product
  inline Mat3 power_series(const Mat3 &X, const Mat3 &X_sq, int terms, const double *coefficient)
  {
    const double i1 = X.trace(), i2 = 0.5 * (i1 * i1 - X_sq.trace()), i3 = X.determinant();
    double alpha = 1.0, beta = 0.0, gamma = 0.0;    // X^n = alpha I + beta X + gamma X^2
    double a = coefficient[0], b = 0.0, c = 0.0;
    for (int n = 1; n <= terms; n++) {
      const double next_alpha = gamma * i3, next_beta = alpha - gamma * i2;
      gamma = beta + gamma * i1;
      alpha = next_alpha;
      beta = next_beta;
      a += coefficient[n] * alpha;
      b += coefficient[n] * beta;
      c += coefficient[n] * gamma;
    }
    Mat3 sum = b * X + c * X_sq;
    sum.diagonal().array() += a;
    return sum;
  }

  // the longest series the limits below need (ln at |X| = 0.3: 31 terms; exp at 1: 19)
  constexpr int MAX_TERMS = 40;
  struct SeriesCoefficients {
    double value[MAX_TERMS + 1];
  };
  // ln(1 + x) = sum (-1)^(n+1) x^n / n
  constexpr SeriesCoefficients log_coefficients()
  {
    SeriesCoefficients out{};
    for (int n = 1; n <= MAX_TERMS; n++) out.value[n] = (n % 2 ? 1.0 : -1.0) / n;
    return out;
  }
  // exp(x) = sum x^n / n!
  constexpr SeriesCoefficients exp_coefficients()
  {
    SeriesCoefficients out{};
    out.value[0] = 1.0;
    for (int n = 1; n <= MAX_TERMS; n++) out.value[n] = out.value[n - 1] / n;
    return out;
  }
  constexpr SeriesCoefficients LOG_SERIES = log_coefficients(), EXP_SERIES = exp_coefficients();

}    // namespace detail

// ln b of a symmetric positive definite b: with s = tr b / 3 and X = b / s - I (traceless),
// ln b = ln(s) I + ln(I + X), the series of ln(I + X) in powers of X
inline Mat3 log_spd(const Mat3 &b)
{
  constexpr double SERIES_LIMIT = 0.3;    // |X| (Frobenius) beyond which the spectral route wins
  const double scale = b.trace() / 3.0;
  if (scale > 0.0) {
    const Mat3 X = detail::symmetric_part(b) / scale - Mat3::Identity();
    const Mat3 X_sq = X * X;
    const double size = std::sqrt(X_sq.trace());    // |X| in the Frobenius norm
    if (size < SERIES_LIMIT) {
      // the terms after X^n / n sum to less than size^(n+1) / (1 - size)
      int terms = 1;
      for (double tail = size * size; tail > detail::UNIT_ROUNDOFF * size * (1.0 - size);
           tail *= size)
        terms++;
      Mat3 log_b = detail::power_series(X, X_sq, terms, detail::LOG_SERIES.value);
      log_b.diagonal().array() += std::log(scale);
      return log_b;
    }
  }
  return detail::spectral(b, [](double value) {
    return std::log(value);
  });
}

// exp z of a symmetric z: the Taylor series of exp(z - t I), t = tr z / 3, times exp(t)
inline Mat3 exp_symmetric(const Mat3 &z)
{
  constexpr double SERIES_LIMIT = 1.0;    // |z - t I| (Frobenius) beyond which spectral wins
  const double mean = z.trace() / 3.0;
  const Mat3 deviator = detail::symmetric_part(z) - mean * Mat3::Identity();
  const Mat3 deviator_sq = deviator * deviator;
  const double size = std::sqrt(deviator_sq.trace());
  if (size >= SERIES_LIMIT)
    return detail::spectral(z, [](double value) {
      return std::exp(value);
    });
  // the terms after size^n / n! sum to less than twice the next one
  int terms = 1;
  for (double term = size; term > 0.5 * detail::UNIT_ROUNDOFF; term *= size / (terms + 1)) terms++;
  return std::exp(mean) *
      detail::power_series(deviator, deviator_sq, terms, detail::EXP_SERIES.value);
}

}    // namespace CSPH

#endif
