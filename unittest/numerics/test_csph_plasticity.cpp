// Tests of the finite-strain J2 return map (csph_plasticity.h): elastic steps, the yield
// surface after a plastic step, plastic incompressibility, the closed form of a radial path in
// one step and in many, objectivity, and the dissipation of the plastic work.

#include "csph_plasticity.h"

#include "gtest/gtest.h"

#include <random>

using namespace CSPH;

namespace {

// the Taylor bar's copper (Pa): E = 117 GPa, nu = 0.35, sigma_y = 0.4 GPa, H = 0.1 GPa
J2Plasticity copper()
{
  const double young = 117.0e9, nu = 0.35;
  J2Plasticity law;
  law.bulk = young / (3.0 * (1.0 - 2.0 * nu));
  law.shear = young / (2.0 * (1.0 + nu));
  law.yield = 0.4e9;
  law.hardening = 0.1e9;
  return law;
}

double deviatoric_norm(const Mat3 &tau)
{
  return (tau - tau.trace() / 3.0 * Mat3::Identity()).norm();
}

Mat3 random_rotation(std::mt19937 &random)
{
  std::normal_distribution<double> normal;
  const Vec3 axis(normal(random), normal(random), normal(random));
  return Eigen::AngleAxisd(normal(random), axis.normalized()).toRotationMatrix();
}

// a deformation gradient with principal log stretches `strain` along random axes, rotated
Mat3 stretched(const Vec3 &strain, std::mt19937 &random)
{
  const Mat3 axes = random_rotation(random);
  const Vec3 stretch = strain.array().exp();
  return random_rotation(random) * axes * stretch.asDiagonal() * axes.transpose();
}

}    // namespace

// below yield the step is Hencky elasticity: tau = K ln J I + 2 G dev ln V, no state change
TEST(Plasticity, ElasticStepIsHencky)
{
  const J2Plasticity law = copper();
  std::mt19937 random(3);
  const Vec3 strain(1.0e-3, -0.4e-3, 0.2e-3);
  const Mat3 F = stretched(strain, random);
  const ReturnMap map = law.return_map(F, PlasticState());
  EXPECT_FALSE(map.plastic);
  EXPECT_EQ(map.dissipation, 0.0);
  EXPECT_EQ(map.state.plastic_strain, 0.0);
  const double J = F.determinant();
  EXPECT_NEAR(map.kirchhoff.trace() / 3.0, law.bulk * std::log(J), 1e-9 * law.bulk * 1e-3);
  const double dev_norm = (strain - Vec3::Constant(strain.sum() / 3.0)).norm();
  EXPECT_NEAR(deviatoric_norm(map.kirchhoff), 2.0 * law.shear * dev_norm, 1e-6 * law.shear * 1e-3);
}

// after a plastic step the stress lies on the hardened yield surface, and det Cp^-1 = 1
TEST(Plasticity, ReturnLandsOnYieldSurfaceAndKeepsVolume)
{
  const J2Plasticity law = copper();
  std::mt19937 random(11);
  std::uniform_real_distribution<double> uniform(-0.2, 0.2);
  for (int trial = 0; trial < 20; trial++) {
    const Mat3 F = stretched(Vec3(uniform(random), uniform(random), uniform(random)), random);
    PlasticState state;
    state.plastic_strain = 0.05 * trial;
    const ReturnMap map = law.return_map(F, state);
    ASSERT_TRUE(map.plastic);
    EXPECT_GT(map.state.plastic_strain, state.plastic_strain);
    EXPECT_NEAR(deviatoric_norm(map.kirchhoff),
                std::sqrt(2.0 / 3.0) * law.yield_stress(map.state.plastic_strain), 1e-9 * law.bulk);
    EXPECT_NEAR(map.state.cp_inverse.determinant(), 1.0, 1e-12);
    // the volumetric response is elastic
    EXPECT_NEAR(map.kirchhoff.trace() / 3.0, law.bulk * std::log(F.determinant()), 1e-9 * law.bulk);
    EXPECT_GT(map.dissipation, 0.0);
  }
}

// a radial path: constrained uniaxial strain ln lambda = e (proportional in log strain), in one
// step and in 200, against the closed form of the equivalent plastic strain
TEST(Plasticity, RadialPathClosedFormInOneStepAndMany)
{
  const J2Plasticity law = copper();
  const double e = 0.05;
  const double trial_norm = 2.0 * law.shear * e * std::sqrt(2.0 / 3.0);
  const double radius = std::sqrt(2.0 / 3.0) * law.yield;
  const double expected =
      std::sqrt(2.0 / 3.0) * (trial_norm - radius) / (2.0 * law.shear + 2.0 * law.hardening / 3.0);
  Mat3 F = Mat3::Identity();
  F(0, 0) = std::exp(e);
  const ReturnMap one = law.return_map(F, PlasticState());
  EXPECT_NEAR(one.state.plastic_strain, expected, 1e-12);

  PlasticState state;
  double dissipated = 0.0;
  ReturnMap step{};
  for (int i = 1; i <= 200; i++) {
    Mat3 Fi = Mat3::Identity();
    Fi(0, 0) = std::exp(e * i / 200.0);
    step = law.return_map(Fi, state);
    state = step.state;
    dissipated += step.dissipation;
  }
  EXPECT_NEAR(state.plastic_strain, expected, 1e-12);
  EXPECT_LT((state.cp_inverse - one.state.cp_inverse).norm(), 1e-12);
  EXPECT_LT((step.kirchhoff - one.kirchhoff).norm(), 1e-6 * law.yield);
  // plastic work: int sigma_y(eps) d eps = sigma_y eps + H eps^2 / 2 (backward Euler: O(step))
  const double work = law.yield * expected + 0.5 * law.hardening * expected * expected;
  EXPECT_NEAR(dissipated, work, 2e-3 * work);
}

// a rigid rotation of the current configuration rotates tau and leaves the state alone
TEST(Plasticity, Objectivity)
{
  const J2Plasticity law = copper();
  std::mt19937 random(5);
  PlasticState state;
  state.cp_inverse = stretched(Vec3(0.1, -0.05, -0.05), random);
  state.cp_inverse = (state.cp_inverse * state.cp_inverse.transpose()).eval();
  state.cp_inverse /= std::cbrt(state.cp_inverse.determinant());
  state.plastic_strain = 0.1;
  const Mat3 F = stretched(Vec3(0.15, -0.1, 0.02), random);
  const Mat3 Q = random_rotation(random);
  const ReturnMap a = law.return_map(F, state), b = law.return_map(Q * F, state);
  ASSERT_TRUE(a.plastic);
  EXPECT_LT((b.kirchhoff - Q * a.kirchhoff * Q.transpose()).norm(), 1e-6 * law.yield);
  EXPECT_LT((b.state.cp_inverse - a.state.cp_inverse).norm(), 1e-12);
  EXPECT_NEAR(b.state.plastic_strain, a.state.plastic_strain, 1e-14);
  EXPECT_NEAR(b.dissipation, a.dissipation, 1e-9 * a.dissipation);
}

// unloading from a plastic state is elastic: the state stays
TEST(Plasticity, UnloadingIsElastic)
{
  const J2Plasticity law = copper();
  Mat3 F = Mat3::Identity();
  F(0, 0) = std::exp(0.05);
  const ReturnMap loaded = law.return_map(F, PlasticState());
  F(0, 0) = std::exp(0.049);
  const ReturnMap unloaded = law.return_map(F, loaded.state);
  EXPECT_FALSE(unloaded.plastic);
  EXPECT_EQ(unloaded.state.plastic_strain, loaded.state.plastic_strain);
  EXPECT_LT(deviatoric_norm(unloaded.kirchhoff), deviatoric_norm(loaded.kirchhoff));
}
