// Unit tests for CSPH::Kernel (src/CSPH/csph_kernel.h): normalisation, derivatives, support and
// smoothness. Everything is checked against independent quadrature / finite differences.

#include "csph_kernel.h"
#include "csph_test_params.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <functional>
#include <string>
#include <tuple>

using CSPH::Kernel;
using CSPH::KernelType;
using CSPHTestCloud::all_kernels_and_dims;
using CSPHTestCloud::kernel_and_dim_name;
using CSPHTestCloud::type_name;

namespace {

constexpr double PI = 3.14159265358979323846;

// composite Simpson rule of f on [a, b] with n (even) intervals
double simpson(const std::function<double(double)> &f, double a, double b, int n)
{
  const double h = (b - a) / n;
  double sum = f(a) + f(b);
  for (int i = 1; i < n; ++i) sum += (i % 2 ? 4.0 : 2.0) * f(a + i * h);
  return sum * h / 3.0;
}

// integral of W(|x|) over the whole space of the kernel's dimension, by radial quadrature;
// the range is split at the cubic spline's joint R/2 so that each piece is smooth.
double kernel_integral(const Kernel &k, double R)
{
  const int d = k.dimension();
  auto integrand = [&](double r) {
    const double w = k.value(r, R);
    if (d == 1) return 2.0 * w;             // both half-lines
    if (d == 2) return 2.0 * PI * r * w;    // polar
    return 4.0 * PI * r * r * w;            // spherical shells
  };
  const int n = 20000;
  return simpson(integrand, 0.0, 0.5 * R, n) + simpson(integrand, 0.5 * R, R, n);
}

// largest |f| on a fine grid of (0, R), used as a scale for tolerances
double max_abs(const std::function<double(double)> &f, double R)
{
  double m = 0.0;
  for (int i = 0; i <= 1000; ++i) m = std::max(m, std::fabs(f(R * i / 1000.0 * 0.999999)));
  return m;
}

class KernelTest : public ::testing::TestWithParam<std::tuple<KernelType, int>> {
 protected:
  KernelType type() const { return std::get<0>(GetParam()); }
  int dim() const { return std::get<1>(GetParam()); }
  Kernel kernel() const { return Kernel(type(), dim()); }
};

}    // namespace

TEST_P(KernelTest, Accessors)
{
  const Kernel k = kernel();
  EXPECT_EQ(k.type(), type());
  EXPECT_EQ(k.dimension(), dim());
}

TEST_P(KernelTest, IntegralOverSupportIsOne)
{
  const Kernel k = kernel();
  for (double R : {1.0, 0.37, 2.6}) {
    SCOPED_TRACE("R = " + std::to_string(R));
    EXPECT_NEAR(kernel_integral(k, R), 1.0, 1e-6);
  }
}

TEST_P(KernelTest, PositiveAndMonotoneInsideSupport)
{
  const Kernel k = kernel();
  const double R = 1.3;
  double previous = k.value(0.0, R);
  EXPECT_GT(previous, 0.0);
  for (int i = 1; i < 1000; ++i) {
    const double r = R * i / 1000.0;
    const double w = k.value(r, R);
    EXPECT_GT(w, 0.0) << "r = " << r;
    EXPECT_LE(w, previous) << "r = " << r;
    EXPECT_LE(k.deriv(r, R), 0.0) << "r = " << r;
    previous = w;
  }
}

TEST_P(KernelTest, DerivMatchesFiniteDifferenceOfValue)
{
  const Kernel k = kernel();
  const double R = 1.3;
  const double h = 1e-5 * R;
  const double scale = max_abs(
      [&](double r) {
        return k.deriv(r, R);
      },
      R);
  ASSERT_GT(scale, 0.0);
  for (int i = 1; i < 400; ++i) {
    const double r = R * (i + 0.37) / 400.0;
    if (r + h >= R) continue;
    const double fd = (k.value(r + h, R) - k.value(r - h, R)) / (2.0 * h);
    EXPECT_NEAR(k.deriv(r, R), fd, 1e-6 * scale) << "r = " << r;
  }
}

TEST_P(KernelTest, Deriv2MatchesFiniteDifferenceOfDeriv)
{
  const Kernel k = kernel();
  const double R = 1.3;
  const double h = 1e-5 * R;
  const double scale = max_abs(
      [&](double r) {
        return k.deriv2(r, R);
      },
      R);
  ASSERT_GT(scale, 0.0);
  for (int i = 1; i < 400; ++i) {
    const double r = R * (i + 0.37) / 400.0;
    if (r + h >= R) continue;
    if (type() == KernelType::CUBIC_SPLINE && std::fabs(r - 0.5 * R) < 2.0 * h)
      continue;    // kink of W''
    const double fd = (k.deriv(r + h, R) - k.deriv(r - h, R)) / (2.0 * h);
    EXPECT_NEAR(k.deriv2(r, R), fd, 1e-6 * scale) << "r = " << r;
    // and the second difference of the value itself
    const double fd2 = (k.value(r + h, R) - 2.0 * k.value(r, R) + k.value(r - h, R)) / (h * h);
    EXPECT_NEAR(k.deriv2(r, R), fd2, 1e-4 * scale) << "r = " << r;
  }
}

TEST_P(KernelTest, SmoothAtOrigin)
{
  // W is a smooth radial function: W'(0) = 0 and W' ~ W''(0) r for small r
  const Kernel k = kernel();
  const double R = 0.8;
  EXPECT_EQ(k.deriv(0.0, R), 0.0);
  const double r = 1e-6 * R;
  EXPECT_NEAR(k.deriv(r, R) / r, k.deriv2(0.0, R), 1e-4 * std::fabs(k.deriv2(0.0, R)));
  EXPECT_LT(k.deriv2(0.0, R), 0.0);
}

TEST_P(KernelTest, ZeroAtAndBeyondSupport)
{
  const Kernel k = kernel();
  const double R = 1.7;
  for (double r : {R, R * (1.0 + 1e-12), 1.0001 * R, 2.0 * R, 10.0 * R}) {
    EXPECT_EQ(k.value(r, R), 0.0) << "r = " << r;
    EXPECT_EQ(k.deriv(r, R), 0.0) << "r = " << r;
    EXPECT_EQ(k.deriv2(r, R), 0.0) << "r = " << r;
  }
}

TEST_P(KernelTest, ContinuousUpToSecondDerivativeAtSupportEdge)
{
  // both kernels are C2: value, slope and curvature go to zero at r -> R from inside
  const Kernel k = kernel();
  const double R = 1.7;
  const double r = R * (1.0 - 1e-6);
  EXPECT_LT(std::fabs(k.value(r, R)), 1e-9 * k.value(0.0, R));
  EXPECT_LT(std::fabs(k.deriv(r, R)),
            1e-9 *
                max_abs(
                    [&](double s) {
                      return k.deriv(s, R);
                    },
                    R));
  EXPECT_LT(std::fabs(k.deriv2(r, R)), 1e-5 * std::fabs(k.deriv2(0.0, R)));
}

TEST_P(KernelTest, ScalesWithSupportRadius)
{
  // W(r; R) = R^-d W(r/R; 1), W'(r; R) = R^-(d+1) W'(r/R; 1), W''(r; R) = R^-(d+2) W''(r/R; 1)
  const Kernel k = kernel();
  const double R = 2.3;
  for (double q : {0.0, 0.1, 0.45, 0.5, 0.77, 0.99}) {
    const double r = q * R;
    EXPECT_NEAR(k.value(r, R), k.value(q, 1.0) / std::pow(R, dim()), 1e-13);
    EXPECT_NEAR(k.deriv(r, R), k.deriv(q, 1.0) / std::pow(R, dim() + 1), 1e-13);
    EXPECT_NEAR(k.deriv2(r, R), k.deriv2(q, 1.0) / std::pow(R, dim() + 2), 1e-13);
  }
}

INSTANTIATE_TEST_SUITE_P(AllKernels, KernelTest, all_kernels_and_dims(), kernel_and_dim_name);

// The cubic spline is a piecewise polynomial joined at q = 1/2 (r = R/2, Monaghan's q_s = 1);
// the B-spline is C2 there, so value, slope and curvature agree from both sides.
TEST(CubicSplineJoint, ContinuousAtHalfSupport)
{
  for (int d = 1; d <= 3; ++d) {
    SCOPED_TRACE("dim = " + std::to_string(d));
    const Kernel k(KernelType::CUBIC_SPLINE, d);
    const double R = 1.9;
    const double rj = 0.5 * R;
    const double eps = 1e-9 * R;
    const double w0 = k.value(0.0, R);
    const double d2 = std::fabs(k.deriv2(0.0, R));
    EXPECT_NEAR(k.value(rj - eps, R), k.value(rj + eps, R), 1e-8 * w0);
    EXPECT_NEAR(k.deriv(rj - eps, R), k.deriv(rj + eps, R), 1e-8 * d2 * R);
    EXPECT_NEAR(k.deriv2(rj - eps, R), k.deriv2(rj + eps, R), 1e-6 * d2);
    EXPECT_NEAR(k.value(rj, R), k.value(rj - eps, R), 1e-8 * w0);
    // the joint value is W(R/2) = (1/4) W(0) for the B-spline (0.25 (2-1)^3 vs 1)
    EXPECT_NEAR(k.value(rj, R), 0.25 * w0, 1e-12 * w0);
  }
}

TEST(Kernel, AtSupportIsIdenticalAndOnlyForItsSupport)
{
  // the copy with precomputed powers of R must give bit-identical values at its support and
  // still evaluate any other support correctly
  for (const KernelType type : {KernelType::CUBIC_SPLINE, KernelType::WENDLAND_C2})
    for (int dim = 1; dim <= 3; ++dim) {
      const Kernel k(type, dim);
      const double R = 1.7;
      const Kernel at = k.at_support(R);
      for (double r = 0.0; r < 1.1 * R; r += 0.013 * R) {
        EXPECT_EQ(at.value(r, R), k.value(r, R));
        EXPECT_EQ(at.deriv(r, R), k.deriv(r, R));
        EXPECT_EQ(at.deriv2(r, R), k.deriv2(r, R));
        EXPECT_EQ(at.deriv(r, 2.3), k.deriv(r, 2.3));
      }
    }
}
