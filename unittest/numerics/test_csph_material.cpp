// Unit tests for src/CSPH/csph_material.h: hyperelastic consistency (P = d psi / d F),
// objectivity, rigid-body invariance, 1-D bar law, small-strain moduli, von Mises stress.

#include "csph_material.h"

#include <gtest/gtest.h>

#include <Eigen/Geometry>

#include <cmath>
#include <random>
#include <string>
#include <vector>

using CSPH::Mat3;
using CSPH::Material;
using CSPH::MaterialModel;
using CSPH::Vec3;

namespace {

// the cylinder constants of the method (kappa = 1.67, mu = 0.3571)
Material linear_volumetric()
{
  Material m;
  m.model = MaterialModel::LINEAR_VOLUMETRIC;
  m.kappa = 1.67;
  return m;
}

Material neo_hookean()
{
  Material m;
  m.model = MaterialModel::NEO_HOOKEAN;
  m.kappa = 1.67;
  m.mu = 0.3571;
  return m;
}

std::vector<std::pair<std::string, Material>> materials()
{
  return {{"linear_volumetric", linear_volumetric()}, {"neo_hookean", neo_hookean()}};
}

Mat3 random_rotation(std::mt19937 &gen)
{
  std::normal_distribution<double> n(0.0, 1.0);
  Eigen::Quaterniond q(n(gen), n(gen), n(gen), n(gen));
  return q.normalized().toRotationMatrix();
}

// I + amplitude * random, redrawn until det > 0.2
Mat3 random_F(std::mt19937 &gen, double amplitude)
{
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  while (true) {
    Mat3 F = Mat3::Identity();
    for (int a = 0; a < 3; ++a)
      for (int b = 0; b < 3; ++b) F(a, b) += amplitude * u(gen);
    if (F.determinant() > 0.2) return F;
  }
}

std::vector<Mat3> sample_Fs()
{
  std::mt19937 gen(12345);
  std::vector<Mat3> Fs;
  for (int i = 0; i < 8; ++i) Fs.push_back(random_F(gen, 0.1));    // near identity
  for (int i = 0; i < 4; ++i) Fs.push_back(random_F(gen, 0.4));    // large deformation
  // strong stretch and compression combined with a rotation
  Fs.push_back(random_rotation(gen) * Vec3(1.8, 0.7, 1.1).asDiagonal().toDenseMatrix());
  return Fs;
}

double max_abs(const Mat3 &m) { return m.cwiseAbs().maxCoeff(); }

}    // namespace

TEST(Material, FirstPiolaIsDerivativeOfEnergy)
{
  for (const auto &[name, mat] : materials()) {
    for (const Mat3 &F : sample_Fs()) {
      SCOPED_TRACE(name);
      ASSERT_GT(F.determinant(), 0.0);
      const Mat3 P = mat.first_piola(F);
      const double h = 1e-6;
      Mat3 fd;
      for (int a = 0; a < 3; ++a)
        for (int b = 0; b < 3; ++b) {
          Mat3 Fp = F, Fm = F;
          Fp(a, b) += h;
          Fm(a, b) -= h;
          fd(a, b) = (mat.energy_density(Fp) - mat.energy_density(Fm)) / (2.0 * h);
        }
      const double scale = std::max(max_abs(P), 1e-3 * mat.kappa);
      EXPECT_LT(max_abs(P - fd), 1e-6 * scale) << "F =\n" << F << "\nP =\n" << P << "\nfd =\n" << fd;
    }
  }
}

TEST(Material, Objectivity)
{
  std::mt19937 gen(777);
  for (const auto &[name, mat] : materials()) {
    for (const Mat3 &F : sample_Fs()) {
      SCOPED_TRACE(name);
      const Mat3 R = random_rotation(gen);
      const Mat3 RF = R * F;
      const Mat3 sigma = mat.cauchy(F);
      const double scale = max_abs(sigma) + 1e-3 * mat.kappa;
      EXPECT_LT(max_abs(mat.cauchy(RF) - R * sigma * R.transpose()), 1e-12 * scale);
      EXPECT_LT(max_abs(mat.first_piola(RF) - R * mat.first_piola(F)), 1e-12 * scale);
      EXPECT_NEAR(mat.energy_density(RF), mat.energy_density(F),
                  1e-12 * (std::fabs(mat.energy_density(F)) + mat.kappa));
    }
  }
}

TEST(Material, RigidRotationIsStressAndEnergyFree)
{
  std::mt19937 gen(31);
  for (const auto &[name, mat] : materials()) {
    SCOPED_TRACE(name);
    EXPECT_NEAR(mat.energy_density(Mat3::Identity()), 0.0, 1e-15);
    EXPECT_LT(max_abs(mat.first_piola(Mat3::Identity())), 1e-15);
    for (int i = 0; i < 10; ++i) {
      const Mat3 R = random_rotation(gen);
      EXPECT_NEAR(mat.energy_density(R), 0.0, 1e-13 * mat.kappa);
      EXPECT_LT(max_abs(mat.first_piola(R)), 1e-13 * mat.kappa);
      EXPECT_LT(max_abs(mat.cauchy(R)), 1e-13 * mat.kappa);
    }
  }
}

TEST(Material, CauchyIsSymmetric)
{
  for (const auto &[name, mat] : materials()) {
    for (const Mat3 &F : sample_Fs()) {
      SCOPED_TRACE(name);
      const Mat3 PFt = mat.first_piola(F) * F.transpose();
      EXPECT_LT(max_abs(PFt - PFt.transpose()), 1e-12 * (max_abs(PFt) + mat.kappa));
      const Mat3 sigma = mat.cauchy(F);
      EXPECT_LT(max_abs(sigma - sigma.transpose()), 1e-12 * (max_abs(sigma) + mat.kappa));
      // sigma = P F^T / J
      EXPECT_LT(max_abs(sigma * F.determinant() - PFt), 1e-12 * (max_abs(PFt) + mat.kappa));
    }
  }
}

TEST(Material, LinearVolumetricIsPurePressure)
{
  // sigma = kappa (J - 1) I for any F, and the shear modulus plays no role
  Material mat = linear_volumetric();
  Material with_mu = mat;
  with_mu.mu = 5.0;
  for (const Mat3 &F : sample_Fs()) {
    const double J = F.determinant();
    EXPECT_LT(max_abs(mat.cauchy(F) - mat.kappa * (J - 1.0) * Mat3::Identity()), 1e-12 * mat.kappa);
    EXPECT_NEAR(mat.energy_density(F), 0.5 * mat.kappa * (J - 1.0) * (J - 1.0), 1e-14);
    EXPECT_EQ(with_mu.energy_density(F), mat.energy_density(F));
    EXPECT_EQ(with_mu.first_piola(F), mat.first_piola(F));
  }
  EXPECT_EQ(with_mu.wave_modulus(), mat.wave_modulus());
}

TEST(Material, NeoHookeanCauchyMatchesSpatialForm)
{
  // sigma = mu J^-5/3 (b - tr b / 3 I) + kappa (J - 1) I, b = F F^T (method section 7)
  const Material mat = neo_hookean();
  for (const Mat3 &F : sample_Fs()) {
    const double J = F.determinant();
    const Mat3 b = F * F.transpose();
    const Mat3 expected = mat.mu * std::pow(J, -5.0 / 3.0) * (b - b.trace() / 3.0 * Mat3::Identity()) +
        mat.kappa * (J - 1.0) * Mat3::Identity();
    const Mat3 sigma = mat.cauchy(F);
    EXPECT_LT(max_abs(sigma - expected), 1e-12 * (max_abs(expected) + mat.kappa));
    // pressure comes from the volumetric part only
    EXPECT_NEAR(sigma.trace() / 3.0, mat.kappa * (J - 1.0), 1e-12 * (max_abs(sigma) + mat.kappa));
  }
}

TEST(Material, NeoHookeanIsochoricStretchHasNoPressure)
{
  const Material mat = neo_hookean();
  for (double l : {0.6, 0.9, 1.2, 2.0}) {
    const Mat3 F = Vec3(l, 1.0 / std::sqrt(l), 1.0 / std::sqrt(l)).asDiagonal();
    ASSERT_NEAR(F.determinant(), 1.0, 1e-14);
    const Mat3 sigma = mat.cauchy(F);
    EXPECT_NEAR(sigma.trace(), 0.0, 1e-13);
    // uniaxial isochoric stretch: tension along x for l > 1, compression for l < 1
    EXPECT_GT((sigma(0, 0) - sigma(1, 1)) * (l - 1.0), 0.0);
    EXPECT_GT(mat.energy_density(F), 0.0);
  }
}

TEST(Material, OneDimensionalBar)
{
  // F = diag(l, 1, 1): the linear/volumetric law is the paper's 1-D bar, P_xx = kappa (l - 1)
  const Material mat = linear_volumetric();
  for (double l : {0.5, 0.9, 0.999, 1.0, 1.001, 1.3, 2.0}) {
    const Mat3 F = Vec3(l, 1.0, 1.0).asDiagonal();
    const Mat3 P = mat.first_piola(F);
    EXPECT_NEAR(P(0, 0), mat.kappa * (l - 1.0), 1e-14) << "l = " << l;
    EXPECT_NEAR(mat.cauchy(F)(0, 0), mat.kappa * (l - 1.0), 1e-14) << "l = " << l;
    EXPECT_NEAR(mat.energy_density(F), 0.5 * mat.kappa * (l - 1.0) * (l - 1.0), 1e-15);
    EXPECT_NEAR(P(0, 1), 0.0, 1e-15);
    EXPECT_NEAR(P(0, 2), 0.0, 1e-15);
  }
}

TEST(Material, SmallStrainModuli)
{
  // the P-wave modulus is the uniaxial-strain tangent dP_xx/dF_xx at F = I; for the
  // neo-Hookean law the shear tangent dP_xy/dF_xy at I is mu
  for (const auto &[name, mat] : materials()) {
    SCOPED_TRACE(name);
    const double h = 1e-6;
    Mat3 Fp = Mat3::Identity(), Fm = Mat3::Identity();
    Fp(0, 0) += h;
    Fm(0, 0) -= h;
    const double tangent = (mat.first_piola(Fp)(0, 0) - mat.first_piola(Fm)(0, 0)) / (2.0 * h);
    EXPECT_NEAR(mat.wave_modulus(), tangent, 1e-8 * mat.wave_modulus());
    EXPECT_GT(mat.wave_modulus(), 0.0);

    Mat3 Sp = Mat3::Identity(), Sm = Mat3::Identity();
    Sp(0, 1) += h;
    Sm(0, 1) -= h;
    const double shear = (mat.first_piola(Sp)(0, 1) - mat.first_piola(Sm)(0, 1)) / (2.0 * h);
    EXPECT_NEAR(shear, mat.mu * (mat.model == MaterialModel::NEO_HOOKEAN), 1e-8 * mat.kappa);
  }
  // consistency with the method's E = 9 kappa mu / (3 kappa + mu), nu: M = E (1-nu)/((1+nu)(1-2nu))
  const Material nh = neo_hookean();
  const double E = 9.0 * nh.kappa * nh.mu / (3.0 * nh.kappa + nh.mu);
  const double nu = (3.0 * nh.kappa - 2.0 * nh.mu) / (2.0 * (3.0 * nh.kappa + nh.mu));
  EXPECT_NEAR(nh.wave_modulus(), E * (1.0 - nu) / ((1.0 + nu) * (1.0 - 2.0 * nu)), 1e-12);
  EXPECT_NEAR(linear_volumetric().wave_modulus(), linear_volumetric().kappa, 0.0);
}

TEST(VonMises, PureShearUniaxialHydrostatic)
{
  const double tau = 0.37;
  Mat3 shear = Mat3::Zero();
  shear(0, 1) = shear(1, 0) = tau;
  EXPECT_NEAR(CSPH::von_mises(shear), std::sqrt(3.0) * tau, 1e-14);

  // pure shear in principal form, diag(tau, -tau, 0), is the same state
  EXPECT_NEAR(CSPH::von_mises(Mat3(Vec3(tau, -tau, 0.0).asDiagonal())), std::sqrt(3.0) * tau, 1e-14);

  // uniaxial stress: von Mises equals |s|
  for (double s : {2.5, -1.2}) EXPECT_NEAR(CSPH::von_mises(Mat3(Vec3(s, 0, 0).asDiagonal())), std::fabs(s), 1e-14);

  // hydrostatic stress has none, and adding it changes nothing; invariant under rotation
  EXPECT_NEAR(CSPH::von_mises(-3.3 * Mat3::Identity()), 0.0, 1e-14);
  std::mt19937 gen(8);
  const Mat3 R = random_rotation(gen);
  Mat3 s;
  s << 1.0, 0.3, -0.2, 0.3, -0.5, 0.7, -0.2, 0.7, 0.4;
  const double vm = CSPH::von_mises(s);
  EXPECT_GT(vm, 0.0);
  EXPECT_NEAR(CSPH::von_mises(s + 4.0 * Mat3::Identity()), vm, 1e-13);
  EXPECT_NEAR(CSPH::von_mises(R * s * R.transpose()), vm, 1e-13);
  // principal-stress formula sqrt(((s1-s2)^2 + (s2-s3)^2 + (s3-s1)^2) / 2)
  const Vec3 p = Eigen::SelfAdjointEigenSolver<Mat3>(s).eigenvalues();
  EXPECT_NEAR(vm,
              std::sqrt(0.5 * ((p[0] - p[1]) * (p[0] - p[1]) + (p[1] - p[2]) * (p[1] - p[2]) +
                               (p[2] - p[0]) * (p[2] - p[0]))),
              1e-13);
}
