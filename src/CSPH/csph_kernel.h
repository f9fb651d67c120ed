/* -*- c++ -*- ----------------------------------------------------------
   CSPH package for LAMMPS: corrected smoothed particle hydrodynamics for solids.
   This file is LAMMPS-independent numerics; see src/CSPH/README.
------------------------------------------------------------------------- */

#ifndef CSPH_KERNEL_H
#define CSPH_KERNEL_H

#include <cmath>

namespace CSPH {

enum class KernelType { CUBIC_SPLINE, WENDLAND_C2 };

// Radial kernel W(r) with compact support radius R (W = 0 for r >= R), normalised so that its
// integral over the active dimensions is one. Normalisation matters only for the Hessian
// (stabilisation); the corrected gradients are invariant to a constant factor.
class Kernel {
 public:
  Kernel(KernelType type = KernelType::CUBIC_SPLINE, int dimension = 3) :
      kind(type), dim(dimension), norm(unit_support_norm(type, dimension))
  {
  }

  // a copy that evaluates support R without computing its powers again: the weights of one
  // particle evaluate the kernel at one support for all partners, and std::pow would cost
  // more than the kernel itself; results are identical
  Kernel at_support(double R) const
  {
    Kernel fixed = *this;
    fixed.fixed_support = R;
    for (int order = 0; order < 3; order++) fixed.fixed_scale[order] = scale(R, order);
    return fixed;
  }

  KernelType type() const { return kind; }
  int dimension() const { return dim; }

  // value, first and second radial derivative at distance r for support radius R
  double value(double r, double R) const { return scale(R, 0) * shape(r / R); }
  double deriv(double r, double R) const { return scale(R, 1) * shape_deriv(r / R); }
  double deriv2(double r, double R) const { return scale(R, 2) * shape_deriv2(r / R); }

 private:
  KernelType kind;
  int dim;
  double norm;    // normalisation constant for R = 1
  double fixed_support = -1.0;
  double fixed_scale[3] = {0.0, 0.0, 0.0};

  double scale(double R, int order) const
  {
    if (R == fixed_support) return fixed_scale[order];
    return norm / std::pow(R, dim + order);
  }

  // Shape functions of q = r/R on [0,1). The cubic B-spline is written with q_s = 2q, i.e. in
  // Monaghan's form with smoothing length h = R/2.
  double shape(double q) const
  {
    if (q >= 1.0) return 0.0;
    if (kind == KernelType::CUBIC_SPLINE) {
      const double s = 2.0 * q;
      if (s < 1.0) return 1.0 - 1.5 * s * s + 0.75 * s * s * s;
      const double t = 2.0 - s;
      return 0.25 * t * t * t;
    }
    const double t = 1.0 - q;
    if (dim == 1) return t * t * t * (1.0 + 3.0 * q);
    return t * t * t * t * (1.0 + 4.0 * q);
  }

  double shape_deriv(double q) const
  {
    if (q >= 1.0) return 0.0;
    if (kind == KernelType::CUBIC_SPLINE) {
      const double s = 2.0 * q;
      if (s < 1.0) return 2.0 * (-3.0 * s + 2.25 * s * s);
      const double t = 2.0 - s;
      return 2.0 * (-0.75 * t * t);
    }
    const double t = 1.0 - q;
    if (dim == 1) return -12.0 * q * t * t;
    return -20.0 * q * t * t * t;
  }

  double shape_deriv2(double q) const
  {
    if (q >= 1.0) return 0.0;
    if (kind == KernelType::CUBIC_SPLINE) {
      const double s = 2.0 * q;
      if (s < 1.0) return 4.0 * (-3.0 + 4.5 * s);
      return 4.0 * 1.5 * (2.0 - s);
    }
    const double t = 1.0 - q;
    if (dim == 1) return -12.0 * t * (1.0 - 3.0 * q);
    return -20.0 * t * t * (1.0 - 4.0 * q);
  }

  // integral of shape(|x|) over the unit ball of the given dimension, inverted
  static double unit_support_norm(KernelType type, int dimension)
  {
    constexpr double pi = 3.14159265358979323846;
    if (type == KernelType::CUBIC_SPLINE) {
      // sigma_d / h^d with h = 1/2: 2/3, 10/(7 pi), 1/pi times 2^d
      if (dimension == 1) return 2.0 / 3.0 * 2.0;
      if (dimension == 2) return 10.0 / (7.0 * pi) * 4.0;
      return 1.0 / pi * 8.0;
    }
    if (dimension == 1) return 5.0 / 4.0;
    if (dimension == 2) return 7.0 / pi;
    return 21.0 / (2.0 * pi);
  }
};

}    // namespace CSPH

#endif
