// Tests of the dispersion analysis (tools/dispersion): the 1-D closed forms of the total
// Lagrangian, hourglass and eta-stabilised symbols, the continuum limit, the FFT against direct
// sums, the symbol against the stiffness assembled particle by particle, and objectivity.

#include "csph_dispersion_fft.h"
#include "csph_modes.h"
#include "csph_time_step.h"

#include "gtest/gtest.h"

#include <random>

using namespace CSPH;
using namespace CSPH::Dispersion;

namespace {

Material unit_neohookean(double nu)
{
  Material law;
  law.model = MaterialModel::NEO_HOOKEAN;
  law.mu = 1.0 / (2.0 * (1.0 + nu));
  law.kappa = 1.0 / (3.0 * (1.0 - 2.0 * nu));
  return law;
}

LatticeSetup line_setup(double hourglass, double eta)
{
  LatticeSetup setup;
  setup.lattice = lattice_by_name("line");
  setup.material.kappa = 1.0;    // linear volumetric, c = 1
  setup.hourglass = hourglass;
  setup.eta = eta;
  return setup;
}

LatticeSetup lattice_setup(const std::string &name, double hourglass)
{
  LatticeSetup setup;
  setup.lattice = lattice_by_name(name);
  setup.material = unit_neohookean(0.3);
  setup.hourglass = hourglass;
  return setup;
}

double omega_line(const LatticeSetup &setup, double theta)
{
  const Stencil st = build_stencil(setup);
  const Tangent A = material_tangent(setup.material, Mat3::Identity(), 1);
  const Symbol s = direct_symbol(st, setup, Vec3(theta, 0.0, 0.0));
  return frequencies(stiffness(s, st, A, 1), st.volume, 1)[0];
}

}    // namespace

// support 2 spacings: the only partners are the nearest two, g = +-1/2, so
// omega = c sin(theta) and the zig-zag (theta = pi) has no stiffness: the zero-energy mode of
// total Lagrangian and of the standard updated Lagrangian at an update
TEST(Dispersion, LineTotalLagrangianIsSineAndZigZagIsFree)
{
  const LatticeSetup setup = line_setup(0.0, 0.0);
  for (double theta : {0.3, 1.0, 2.0, 2.8})
    EXPECT_NEAR(omega_line(setup, theta), std::sin(theta), 1e-9);
  EXPECT_NEAR(omega_line(setup, M_PI), 0.0, 1e-7);
}

// the hourglass energy adds alpha kappa (1 - cos theta)^2: the zig-zag gets 4 alpha c^2
TEST(Dispersion, LineHourglassSymbol)
{
  for (double alpha : {0.1, 0.25, 1.0}) {
    const LatticeSetup setup = line_setup(alpha, 0.0);
    for (double theta : {0.5, 1.5, 2.5, M_PI}) {
      const double expected =
          std::sqrt(std::pow(std::sin(theta), 2) + alpha * std::pow(1.0 - std::cos(theta), 2));
      EXPECT_NEAR(omega_line(setup, theta), expected, 1e-9) << alpha << " " << theta;
    }
  }
}

// the paper's form: Delta gamma_s = i sin(theta) - eta (1 - cos theta)^2 (method.md 5.1), so the
// zig-zag stiffness is 16 eta^2 kappa / Delta^2 and omega = 4 eta c / Delta
TEST(Dispersion, LineEtaSymbol)
{
  for (double eta : {0.3, 1.0}) {
    const LatticeSetup setup = line_setup(0.0, eta);
    for (double theta : {0.7, 1.9, M_PI}) {
      const double expected =
          std::sqrt(std::pow(std::sin(theta), 2) + eta * eta * std::pow(1.0 - std::cos(theta), 4));
      EXPECT_NEAR(omega_line(setup, theta), expected, 1e-9) << eta << " " << theta;
    }
    EXPECT_NEAR(omega_line(setup, M_PI), 4.0 * eta, 1e-9);
  }
}

// as k -> 0 the branches tend to c_s |k| (twice in 3-D) and c_P |k|, with or without the
// hourglass energy, on every lattice
TEST(Dispersion, ContinuumLimit)
{
  const double nu = 0.3, mu = 1.0 / (2.0 * (1.0 + nu)), kappa = 1.0 / (3.0 * (1.0 - 2.0 * nu));
  const double c_s = std::sqrt(mu), c_p = std::sqrt(kappa + 4.0 * mu / 3.0);
  for (const char *name : {"square", "hexagonal", "cubic", "fcc"})
    for (double alpha : {0.0, 0.25}) {
      const LatticeSetup setup = lattice_setup(name, alpha);
      const Stencil st = build_stencil(setup);
      const int dim = setup.lattice.dim;
      const Tangent A = material_tangent(setup.material, Mat3::Identity(), dim);
      const Vec3 k = 1.0e-3 * Vec3(0.6, 0.8 * (dim > 1), 0.3 * (dim > 2)).normalized();
      const auto omega =
          frequencies(stiffness(direct_symbol(st, setup, k), st, A, dim), st.volume, dim);
      for (int b = 0; b + 1 < dim; b++) EXPECT_NEAR(omega[b] / k.norm(), c_s, 1e-5) << name;
      EXPECT_NEAR(omega[dim - 1] / k.norm(), c_p, 1e-5) << name;
    }
}

// the FFT over the zone grid gives the direct sums at every grid point
TEST(Dispersion, FftEqualsDirectSums)
{
  for (const char *name : {"line", "hexagonal", "fcc"})
    for (double eta : {0.0, 1.0}) {
      LatticeSetup setup = lattice_setup(name, 0.25);
      setup.eta = eta;
      const Stencil st = build_stencil(setup);
      double worst = 0.0;
      for (const ZonePoint &p : zone_symbols(st, setup, 2 * st.reach + 3)) {
        const Symbol direct = direct_symbol(st, setup, p.k);
        worst = std::max({worst, (direct.gamma - p.symbol.gamma).norm(),
                          std::abs(direct.nonaffine - p.symbol.nonaffine)});
      }
      EXPECT_LT(worst, 1e-12) << name << " eta " << eta;
    }
}

// at random k, the symbol equals the Fourier sum of the stiffness blocks K_0m that
// csph_modes.h assembles particle by particle for an interior particle of a finite patch
TEST(Dispersion, SymbolIsFourierSumOfAssembledStiffness)
{
  for (const char *name : {"square", "hexagonal"}) {
    const LatticeSetup setup = lattice_setup(name, 0.25);
    Body body;
    body.dim = 2;
    body.material = setup.material;
    body.hourglass = setup.hourglass;
    body.support = setup.support;
    const int half = 7;
    int centre = -1;
    for (int i = -half; i <= half; i++)
      for (int j = -half; j <= half; j++) {
        if (i == 0 && j == 0) centre = int(body.position.size());
        body.position.push_back(setup.lattice.cell.transpose() * Vec3(i, j, 0));
        body.volume.push_back(build_stencil(setup).volume);
        body.held.push_back(false);
      }
    const Eigen::MatrixXd K = body_stiffness(body);
    const Stencil st = build_stencil(setup);
    const Tangent A = material_tangent(setup.material, Mat3::Identity(), 2);
    std::mt19937 random(7);
    std::uniform_real_distribution<double> uniform(-M_PI, M_PI);
    for (int trial = 0; trial < 5; trial++) {
      const Vec3 k(uniform(random), uniform(random), 0.0);
      Eigen::Matrix2cd sum = Eigen::Matrix2cd::Zero();
      for (int m = 0; m < int(body.position.size()); m++) {
        const Complex phase =
            std::exp(Complex(0.0, k.dot(body.position[m] - body.position[centre])));
        sum += phase * K.block<2, 2>(2 * centre, 2 * m).cast<Complex>();
      }
      const CMat3 symbol = stiffness(direct_symbol(st, setup, k), st, A, 2);
      EXPECT_LT((sum - symbol.topLeftCorner<2, 2>()).norm(), 1e-9 * sum.norm()) << name;
    }
  }
}

// linearised about a rigid rotation the frequencies are those about the reference state; a
// stretch changes them (at wave vectors where the material, not only the hourglass energy, is
// stiff: at X = (pi, 0, 0) the corrected gradient is blind)
TEST(Dispersion, RotationLeavesFrequenciesStretchChangesThem)
{
  LatticeSetup setup = lattice_setup("cubic", 0.25);
  const Stencil st = build_stencil(setup);
  const Mat3 rotation = Eigen::AngleAxisd(0.7, Vec3(1.0, 2.0, 3.0).normalized()).toRotationMatrix();
  const Tangent reference = material_tangent(setup.material, Mat3::Identity(), 3);
  const Tangent rotated = material_tangent(setup.material, rotation, 3);
  const Tangent stretched = material_tangent(setup.material, 1.1 * Mat3::Identity(), 3);
  for (const Vec3 &k : {Vec3(0.4, 1.1, -2.0), Vec3(M_PI, 0.3, 0.0), Vec3(2.0, 2.0, 2.0)}) {
    const Symbol s = direct_symbol(st, setup, k);
    const auto a = frequencies(stiffness(s, st, reference, 3), st.volume, 3);
    const auto b = frequencies(stiffness(s, st, rotated, 3), st.volume, 3);
    const auto c = frequencies(stiffness(s, st, stretched, 3), st.volume, 3);
    for (int i = 0; i < 3; i++) EXPECT_NEAR(a[i], b[i], 1e-6 * a[2]);
    EXPECT_GT(std::abs(a[2] - c[2]), 1e-3 * a[2]);
  }
}

// the largest symbol of the hourglass energy on each lattice stays below the constant that
// fix csph/dt uses (csph_time_step.h)
TEST(Dispersion, HourglassSymbolBelowTimeStepConstant)
{
  for (const char *name : {"line", "square", "hexagonal", "cubic", "fcc"}) {
    const LatticeSetup setup = lattice_setup(name, 0.25);
    const Stencil st = build_stencil(setup);
    double largest = 0.0;
    for (const ZonePoint &p : zone_symbols(st, setup, 16))
      largest = std::max(largest, setup.lattice.dim * p.symbol.nonaffine / st.moment.trace());
    EXPECT_LE(largest, HOURGLASS_SYMBOL_MAX[setup.lattice.dim] * (1.0 + 1e-12)) << name;
    EXPECT_GT(largest, 0.85 * HOURGLASS_SYMBOL_MAX[setup.lattice.dim]) << name;
  }
}

// with support 2 spacings the corrected gradient is blind at k in {0, pi}^d without 0 on the
// square and simple cubic lattices (method.md, appendix A): 2^d - 1 wave vectors, d modes each,
// of zero TL0 frequency; the hourglass energy gives every one of them a frequency of at least
// c_s / spacing
TEST(Dispersion, MechanismsOfTL0AreHeldByHourglassEnergy)
{
  for (const char *name : {"square", "cubic"}) {
    const LatticeSetup setup = lattice_setup(name, 0.25);
    const int dim = setup.lattice.dim;
    const Stencil st = build_stencil(setup);
    const Tangent A = material_tangent(setup.material, Mat3::Identity(), dim);
    LatticeSetup plain_setup = setup;
    plain_setup.hourglass = 0.0;
    const Stencil plain = build_stencil(plain_setup);
    int blind = 0;
    for (const ZonePoint &p : zone_symbols(st, setup, 8)) {
      if (!p.blind) continue;
      blind++;
      const auto without = frequencies(stiffness(p.symbol, plain, A, dim), st.volume, dim);
      const auto with = frequencies(stiffness(p.symbol, st, A, dim), st.volume, dim);
      EXPECT_NEAR(without.back(), 0.0, 1e-6) << name;
      EXPECT_GE(with.front(), std::sqrt(setup.material.mu) * (1.0 - 1e-9)) << name;
    }
    EXPECT_EQ(blind, (1 << dim) - 1) << name;
  }
}

// the sparse inverse iteration finds the lowest frequency of the dense eigen solver (a plate
// of 7 particles across, clamped at one end)
TEST(Dispersion, SparseLowestModeEqualsDense)
{
  Body body;
  body.dim = 2;
  body.material = unit_neohookean(0.3975);
  body.support = 2.0;
  for (int i = -4; i <= 30; i++)
    for (int j = 0; j < 7; j++) {
      body.position.emplace_back(i, j, 0.0);
      body.volume.push_back(1.0);
      body.held.push_back(i <= 0);
    }
  const double dense = body_frequencies(body).front();
  EXPECT_GT(dense, 0.0);
  EXPECT_NEAR(lowest_frequency(body), dense, 1e-9 * dense);
}

// A J2 solid that has flowed to the isochoric compression S along x, its elastic strain zero:
// at S = 1 its tangent is the elastic one; compressed, the reference stencil's largest frequency
// grows as 1/S (its stiffness in the reference weights as F^-1 C F^-T), so the stable step
// follows lambda_min(F) = S, the spacing that fix csph/dt takes for a plastic particle
TEST(Dispersion, FlowedStencilStableStepFollowsTheCompression)
{
  for (const char *name : {"square", "cubic"}) {
    for (double hourglass : {0.0, 0.25}) {
      const LatticeSetup setup = lattice_setup(name, hourglass);
      const int dim = setup.lattice.dim;
      const Tangent elastic = material_tangent(setup.material, Mat3::Identity(), dim);
      const Tangent unflowed = flowed_tangent(setup.material, Mat3::Identity(), dim);
      for (int i = 0; i < 81; i++) EXPECT_NEAR(unflowed[i], elastic[i], 1e-6) << name;
      const Stencil st = build_stencil(setup);
      const auto largest = [&](double S) {
        const Tangent A = flowed_tangent(setup.material, isochoric_compression(S, dim), dim);
        double omega_max = 0.0;
        for (const ZonePoint &p : zone_symbols(st, setup, 16))
          omega_max = std::max(omega_max,
                               frequencies(stiffness(p.symbol, st, A, dim), st.volume, dim).back());
        return omega_max;
      };
      const double at_08 = 0.8 * largest(0.8);
      for (double S : {0.5, 0.25}) EXPECT_NEAR(S * largest(S), at_08, 0.02 * at_08) << name << S;
      EXPECT_NEAR(isochoric_compression(0.5, dim).determinant(), 1.0, 1e-12);
    }
  }
}
