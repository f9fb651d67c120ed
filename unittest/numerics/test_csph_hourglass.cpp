// Unit tests for src/CSPH/csph_hourglass.h and the least-squares gradient it
// rests on (csph_correction.h): the fit is exact for linear fields with any
// kernel distances, the hourglass energy vanishes for affine motion and is
// objective, its derivative with respect to F vanishes at the fit, the force
// formula c w d - F c M G is minus its gradient (also of the yield-limited
// energy, scaled), and the weakest lattice
// zero-energy mode gets omega^2 = 4 alpha G / (rho spacing^2) in every
// dimension. On perturbed blocks in 1-D, 2-D and 3-D, at interior, face and
// corner particles.

#include "csph_hourglass.h"
#include "csph_test_params.h"

#include <gtest/gtest.h>

#include <cmath>
#include <random>
#include <string>
#include <vector>

using CSPH::Kernel;
using CSPH::Mat3;
using CSPH::Vec3;

using namespace CSPHTestCloud;

namespace {

// one particle's least-squares gradient with kernel distances |m d_k| (a metric
// m)
struct Fit {
  Neighbourhood nb;
  std::vector<double> distance, w;
  std::vector<Vec3> G;
  CSPH::GradientFit fit;
};

Fit fit_at(const Kernel &kernel, const Cloud &c, int j, double radius, double support,
           const Mat3 &metric)
{
  Fit f;
  f.nb = partners(c, j, radius);
  const int n = f.nb.size();
  f.distance.resize(n);
  f.w.resize(n);
  f.G.resize(n);
  for (int k = 0; k < n; ++k) f.distance[k] = c.active.project(metric * f.nb.offset[k]).norm();
  f.fit =
      CSPH::least_squares_gradient(kernel, support, c.active, n, f.distance.data(),
                                   f.nb.offset.data(), f.nb.volume.data(), f.G.data(), f.w.data());
  return f;
}

// F = sum_k d_k G_k^T on the active block, the identity on held directions
Mat3 gradient(const Fit &f, const std::vector<Vec3> &d, const CSPH::ActiveDims &active)
{
  Mat3 F = active.held_identity();
  for (int k = 0; k < f.nb.size(); ++k) F += d[k] * f.G[k].transpose();
  return F;
}

// E = 1/2 c sum_k w_k |d_k - F D_k|^2 computed directly
double direct_energy(const Fit &f, double c, const std::vector<Vec3> &d, const Mat3 &F)
{
  double e = 0.0;
  for (int k = 0; k < f.nb.size(); ++k)
    e += 0.5 * c * f.w[k] * (d[k] - F * f.nb.offset[k]).squaredNorm();
  return e;
}

// the fitted offsets A D_k with a random non-affine part of up to `amplitude`
std::vector<Vec3> rough_offsets(const Fit &f, const CSPH::ActiveDims &active, const Mat3 &A,
                                double amplitude, std::mt19937 &gen)
{
  std::uniform_real_distribution<double> noise(-amplitude, amplitude);
  std::vector<Vec3> d(f.nb.size());
  for (int k = 0; k < f.nb.size(); ++k)
    d[k] = A * f.nb.offset[k] + active.project(Vec3(noise(gen), noise(gen), noise(gen)));
  return d;
}

// minus the central-difference gradient (step h) of energy(offsets) with respect to every third
// partner offset equals pair_force(k), the force the pass applies to partner k, to 1e-6 of
// |slope| + force_scale
template <class Energy, class PairForce>
void expect_force_is_gradient(const Fit &f, const CSPH::ActiveDims &active,
                              const std::vector<Vec3> &d, double h, double force_scale,
                              Energy energy, PairForce pair_force, const std::string &name)
{
  for (int k = 0; k < f.nb.size(); k += 3)
    for (int a = 0; a < 3; ++a) {
      if (!active[a]) continue;
      std::vector<Vec3> up = d, down = d;
      up[k][a] += h;
      down[k][a] -= h;
      const double slope = (energy(up) - energy(down)) / (2.0 * h);
      EXPECT_NEAR(pair_force(k)[a], slope, 1.0e-6 * (std::abs(slope) + force_scale))
          << name << " partner " << k << " direction " << a;
    }
}

class HourglassTest : public ::testing::TestWithParam<KernelAndDim> {
 protected:
  Kernel kernel() const { return Kernel(std::get<0>(GetParam()), dim()); }
  int dim() const { return std::get<1>(GetParam()); }
  static constexpr double DX = 0.37, SUPPORT = 2.0 * DX;
  Cloud cloud() const { return make_cloud(active_for(dim()), 6, DX, 0.2, 99u + dim()); }
  std::mt19937 gen{5};
  // a site's fit with the penalty of stiffness 1.3 on unit volume: c and c M
  struct Penalised {
    Fit f;
    double coefficient;
    Mat3 scaled;
  };
  Penalised penalised(const Cloud &c, const Site &s) const
  {
    Penalised p;
    p.f = fit_at(kernel(), c, c.index(s.i, s.j, s.k), SUPPORT, SUPPORT, Mat3::Identity());
    p.coefficient = CSPH::hourglass_coefficient(1.3, 1.0, p.f.fit.moment, dim());
    p.scaled = p.coefficient * p.f.fit.moment;
    return p;
  }
  Mat3 active_matrix(const Mat3 &A) const
  {
    const Mat3 keep = active_identity(active_for(dim()));
    return keep * A * keep + active_for(dim()).held_identity();
  }
};

}    // namespace

// the fit reproduces every linear field whatever the kernel distances (a
// deformed metric)
TEST_P(HourglassTest, LeastSquaresGradientIsExactForLinearFields)
{
  const Cloud c = cloud();
  for (const Site &s : sites(dim())) {
    const Mat3 metric = Mat3::Identity() + 0.3 * random_matrix(gen);
    const Fit f = fit_at(kernel(), c, c.index(s.i, s.j, s.k), SUPPORT, 1.5 * SUPPORT, metric);
    ASSERT_GT(f.fit.rcond, 1.0e-6) << s.name;
    const Mat3 A = active_matrix(Mat3::Identity() + 0.4 * random_matrix(gen));
    std::vector<Vec3> d(f.nb.size());
    for (int k = 0; k < f.nb.size(); ++k) d[k] = A * f.nb.offset[k];
    EXPECT_LT((gradient(f, d, c.active) - A).norm(), 1.0e-12) << s.name;
  }
}

// zero for affine motion (rigid rotations included); objective: rotating the
// offsets keeps it
TEST_P(HourglassTest, EnergyVanishesForAffineMotionAndIsObjective)
{
  const Cloud c = cloud();
  std::uniform_real_distribution<double> noise(-0.05 * DX, 0.05 * DX);
  for (const Site &s : sites(dim())) {
    const Fit f = fit_at(kernel(), c, c.index(s.i, s.j, s.k), SUPPORT, SUPPORT, Mat3::Identity());
    const double coefficient = CSPH::hourglass_coefficient(0.7e5, 1.0, f.fit.moment, dim());
    const Mat3 scaled = coefficient * f.fit.moment;
    const Mat3 A = active_matrix(Mat3::Identity() + 0.3 * random_matrix(gen));
    std::vector<Vec3> affine(f.nb.size()), rough(f.nb.size()), turned(f.nb.size());
    double squares_affine = 0.0, squares_rough = 0.0, squares_turned = 0.0;
    const Mat3 R = dim() == 3 ? random_rotation(gen) : Mat3::Identity();
    for (int k = 0; k < f.nb.size(); ++k) {
      affine[k] = A * f.nb.offset[k];
      rough[k] = affine[k] + c.active.project(Vec3(noise(gen), noise(gen), noise(gen)));
      turned[k] = R * rough[k];
      squares_affine += coefficient * f.w[k] * affine[k].squaredNorm();
      squares_rough += coefficient * f.w[k] * rough[k].squaredNorm();
      squares_turned += coefficient * f.w[k] * turned[k].squaredNorm();
    }
    const double scale = coefficient * f.fit.moment.trace() * DX * DX;
    const Mat3 F_affine = gradient(f, affine, c.active);
    EXPECT_LT(std::abs(CSPH::hourglass_energy(squares_affine, F_affine, scaled)), 1.0e-12 * scale)
        << s.name;
    EXPECT_LT(direct_energy(f, coefficient, affine, F_affine), 1.0e-20 * scale) << s.name;
    const double e_rough =
        CSPH::hourglass_energy(squares_rough, gradient(f, rough, c.active), scaled);
    EXPECT_NEAR(e_rough, direct_energy(f, coefficient, rough, gradient(f, rough, c.active)),
                1.0e-9 * e_rough)
        << s.name;
    EXPECT_GT(e_rough, 1.0e-6 * scale) << s.name;
    const double e_turned =
        CSPH::hourglass_energy(squares_turned, gradient(f, turned, c.active), scaled);
    EXPECT_NEAR(e_turned, e_rough, 1.0e-9 * e_rough) << s.name;
  }
}

// dE/dF = 0 at the fit, and minus the gradient with respect to the offsets is
// the force c w_k d_k - (F c M) G_k that the force pass applies
TEST_P(HourglassTest, ForceIsMinusEnergyGradient)
{
  const Cloud c = cloud();
  for (const Site &s : sites(dim())) {
    const Penalised p = penalised(c, s);
    const Mat3 A = active_matrix(Mat3::Identity() + 0.2 * random_matrix(gen));
    const std::vector<Vec3> d = rough_offsets(p.f, c.active, A, 0.08 * DX, gen);
    const Mat3 F = gradient(p.f, d, c.active);
    const double h = 1.0e-6 * DX;
    for (int a = 0; a < 3; ++a)
      for (int b = 0; b < 3; ++b) {    // dE/dF at fixed offsets
        if (!c.active[a] || !c.active[b]) continue;
        Mat3 dF = Mat3::Zero();
        dF(a, b) = h;
        const double slope = (direct_energy(p.f, p.coefficient, d, F + dF) -
                              direct_energy(p.f, p.coefficient, d, F - dF)) /
            (2.0 * h);
        EXPECT_LT(std::abs(slope), 1.0e-7) << s.name << " dE/dF(" << a << "," << b << ")";
      }
    const Mat3 stress = CSPH::hourglass_stress(F, p.scaled);
    expect_force_is_gradient(
        p.f, c.active, d, h, p.coefficient * DX * DX,
        [&](const std::vector<Vec3> &x) {
          return direct_energy(p.f, p.coefficient, x, gradient(p.f, x, c.active));
        },
        [&](int k) {
          return Vec3(p.coefficient * p.f.w[k] * d[k] + stress * p.f.G[k]);
        },
        s.name);
  }
}

// the yield-limited penalty of a plastic material: below the strain limit it is the quadratic
// energy; beyond, the energy is the Huber continuation and minus its gradient is the quadratic
// force scaled by limit / strain
TEST_P(HourglassTest, LimitedForceIsMinusLimitedEnergyGradient)
{
  const Cloud c = cloud();
  for (const Site &s : sites(dim())) {
    const Penalised p = penalised(c, s);
    const std::vector<Vec3> d = rough_offsets(p.f, c.active, Mat3::Identity(), 0.08 * DX, gen);
    const Mat3 F = gradient(p.f, d, c.active);
    const double quadratic = direct_energy(p.f, p.coefficient, d, F);
    const double strain = std::sqrt(2.0 * quadratic / p.scaled.trace());
    ASSERT_GT(strain, 1.0e-3) << s.name;
    // above the strain: unchanged
    const CSPH::HourglassLimit loose = CSPH::limit_hourglass(quadratic, p.scaled, 1.01 * strain);
    EXPECT_EQ(loose.scale, 1.0) << s.name;
    EXPECT_EQ(loose.energy, quadratic) << s.name;
    // at the strain the two branches meet
    EXPECT_NEAR(CSPH::limit_hourglass(quadratic, p.scaled, strain).energy, quadratic,
                1.0e-12 * quadratic)
        << s.name;
    const double limit = 0.3 * strain;
    const CSPH::HourglassLimit limited = CSPH::limit_hourglass(quadratic, p.scaled, limit);
    EXPECT_NEAR(limited.scale, 0.3, 1.0e-12) << s.name;
    EXPECT_LT(limited.energy, quadratic) << s.name;
    const Mat3 stress = CSPH::hourglass_stress(F, p.scaled);
    expect_force_is_gradient(
        p.f, c.active, d, 1.0e-6 * DX, p.coefficient * DX * DX,
        [&](const std::vector<Vec3> &x) {
          const double e = direct_energy(p.f, p.coefficient, x, gradient(p.f, x, c.active));
          return CSPH::limit_hourglass(e, p.scaled, limit).energy;
        },
        [&](int k) {
          return Vec3(limited.scale * (p.coefficient * p.f.w[k] * d[k] + stress * p.f.G[k]));
        },
        s.name);
  }
  // no limit (0), and no penalty (tr c M = 0), leave the energy alone
  EXPECT_EQ(CSPH::limit_hourglass(2.0, Mat3::Identity(), 0.0).energy, 2.0);
  EXPECT_EQ(CSPH::limit_hourglass(2.0, Mat3::Zero(), 0.1).scale, 1.0);
}

INSTANTIATE_TEST_SUITE_P(CSPH, HourglassTest, all_kernels_and_dims(), kernel_and_dim_name);

// on a square or cubic lattice with support 2 spacings, the zig-zag along one
// axis, u_k = e (-1)^{X_k}, leaves F = I and gives each particle the energy 2
// alpha G V e^2 / spacing^2 (hence omega^2 = 4 alpha G / (rho spacing^2)) in
// 1-D, 2-D and 3-D alike
TEST(HourglassLattice, WeakestModeEnergyIsDimensionIndependent)
{
  const double spacing = 0.5, amplitude = 1.0e-3, stiffness = 2.0e5;
  for (int dim = 1; dim <= 3; ++dim) {
    CSPHTestCloud::Cloud c = make_cloud(active_for(dim), 5, spacing, 0.0, 1u, Vec3::Zero());
    for (double &v : c.volume) v = std::pow(spacing, dim);
    const int j = c.index(2, dim >= 2 ? 2 : 0, dim >= 3 ? 2 : 0);
    const Kernel kernel(CSPH::KernelType::CUBIC_SPLINE, dim);
    const double support = 2.0 * spacing * (1.0 - 1.0e-10);
    const Fit f = fit_at(kernel, c, j, support, support, Mat3::Identity());
    std::vector<Vec3> d(f.nb.size());
    for (int k = 0; k < f.nb.size(); ++k) {
      const bool odd = std::lround(f.nb.offset[k][0] / spacing) % 2 != 0;
      d[k] = f.nb.offset[k] + Vec3(odd ? -2.0 * amplitude : 0.0, 0.0, 0.0);
    }
    const Mat3 F = gradient(f, d, c.active);
    EXPECT_LT((F - Mat3::Identity()).norm(), 1.0e-12) << dim << "-D";
    const double volume = c.volume[j];
    const double coefficient = CSPH::hourglass_coefficient(stiffness, volume, f.fit.moment, dim);
    const double expected = 2.0 * stiffness * volume * amplitude * amplitude / (spacing * spacing);
    EXPECT_NEAR(direct_energy(f, coefficient, d, F), expected, 1.0e-10 * expected) << dim << "-D";
  }
}

// the stretch measure of the direct updated Lagrangian form: max |ln lambda| of A, and the
// quick decision that skips the eigenvalues when A is close to a rotation
TEST(LogStretch, PrincipalStretchesOfRotatedStretches)
{
  std::mt19937 gen(3);
  for (int trial = 0; trial < 20; ++trial) {
    const double a = std::exp(std::uniform_real_distribution<>(-1.0, 1.0)(gen));
    const double b = std::exp(std::uniform_real_distribution<>(-0.3, 0.3)(gen));
    const Mat3 R = random_rotation(gen), Q = random_rotation(gen);
    const Mat3 A = R * Vec3(a, b, 1.0).asDiagonal() * Q.transpose();
    const double expected = std::max(std::abs(std::log(a)), std::abs(std::log(b)));
    EXPECT_NEAR(CSPH::largest_log_stretch(A), expected, 1.0e-12);
    for (const double limit : {0.05, 0.2, std::log(2.0)})
      if (std::abs(expected - limit) > 1.0e-9)
        EXPECT_EQ(CSPH::log_stretch_exceeds(A, limit), expected > limit)
            << "stretches " << a << ", " << b << ", limit " << limit;
  }
  EXPECT_EQ(CSPH::largest_log_stretch(Mat3::Identity()), 0.0);
}

// the smallest principal stretch of fix csph/dt's plastic spacing: R diag(a, b, c) Q^T, with
// stretches apart, nearly equal and equal (where the closed form's angle is undetermined)
TEST(Linalg, SmallestStretch)
{
  std::mt19937 gen(17);
  std::uniform_real_distribution<double> stretch(0.05, 3.0);
  for (int sample = 0; sample < 2000; sample++) {
    const double a = stretch(gen), b = sample % 3 ? stretch(gen) : a * (1.0 + 1.0e-9),
                 c = sample % 5 ? stretch(gen) : a;
    const Mat3 R = random_rotation(gen), Q = random_rotation(gen);
    const Mat3 A = R * Vec3(a, b, c).asDiagonal() * Q.transpose();
    const double expected = std::min({a, b, c});
    const double scale = a * a + b * b + c * c;
    EXPECT_NEAR(CSPH::smallest_stretch(A) * CSPH::smallest_stretch(A), expected * expected,
                1.0e-7 * scale)
        << "stretches " << a << ", " << b << ", " << c;
  }
  EXPECT_DOUBLE_EQ(CSPH::smallest_stretch(2.0 * Mat3::Identity()), 2.0);
  EXPECT_DOUBLE_EQ(CSPH::smallest_stretch(Vec3(1.0, 1.0, 0.5).asDiagonal()), 0.5);
}
