// Tests of the tensor logarithm and exponential (csph_symmetric_functions.h): against the
// spectral decomposition near the identity (series) and far from it (fallback), with repeated
// principal values, exp and log as inverses, and the isotropic scaling exact.

#include "csph_symmetric_functions.h"

#include "gtest/gtest.h"

#include <random>

using namespace CSPH;

namespace {

Mat3 random_rotation(std::mt19937 &random)
{
  std::normal_distribution<double> normal;
  const Vec3 axis(normal(random), normal(random), normal(random));
  return Eigen::AngleAxisd(normal(random), axis.normalized()).toRotationMatrix();
}

// R diag(exp(logs)) R^T, R a random rotation: a tensor whose logarithm has principal values `logs`
Mat3 tensor_with_logs(const Vec3 &logs, std::mt19937 &random)
{
  const Mat3 R = random_rotation(random);
  return R * Vec3(logs.array().exp()).asDiagonal() * R.transpose();
}

Mat3 spectral_log(const Mat3 &b)
{
  return detail::spectral(b, [](double value) { return std::log(value); });
}

}    // namespace

// ln b against the logarithm it was built from, over elastic strains from 1e-8 to beyond the
// series' limit, at any mean (volumetric) strain: within a few units of round-off, and on
// average no less accurate than the spectral decomposition
TEST(SymmetricFunctions, LogIsExactToRoundoff)
{
  std::mt19937 random(11);
  std::uniform_real_distribution<double> uniform(-1.0, 1.0);
  for (double size : {1.0e-8, 1.0e-5, 1.0e-3, 1.0e-2, 0.1, 0.25, 0.6, 2.0}) {
    double error_sum = 0.0, spectral_error_sum = 0.0;
    for (int sample = 0; sample < 500; sample++) {
      const Mat3 R = random_rotation(random);
      const Vec3 logs = size * Vec3(uniform(random), uniform(random), uniform(random)) +
          Vec3::Constant(0.3 * uniform(random));
      const Mat3 b = R * Vec3(logs.array().exp()).asDiagonal() * R.transpose();
      const Mat3 exact = R * logs.asDiagonal() * R.transpose();
      const double error = (log_spd(b) - exact).norm();
      EXPECT_LT(error, 4.0e-15 * (1.0 + exact.norm())) << "size " << size;
      error_sum += error;
      spectral_error_sum += (spectral_log(b) - exact).norm();
    }
    EXPECT_LE(error_sum, 1.1 * spectral_error_sum) << "size " << size;
  }
}

// a multiple of the identity, and principal values that coincide (where eigenvectors are
// undetermined but the function is not), come out exact
TEST(SymmetricFunctions, RepeatedPrincipalValues)
{
  std::mt19937 random(5);
  EXPECT_LT((log_spd(2.5 * Mat3::Identity()) - std::log(2.5) * Mat3::Identity()).norm(), 1.0e-15);
  for (int sample = 0; sample < 100; sample++) {
    const Vec3 logs(1.0e-3, 1.0e-3, -2.0e-3 + 1.0e-13 * sample);
    const Mat3 b = tensor_with_logs(logs, random);
    EXPECT_LT((log_spd(b) - spectral_log(b)).norm(), 4.0e-15);
  }
}

TEST(SymmetricFunctions, ExpMatchesSpectralAndInvertsLog)
{
  std::mt19937 random(7);
  std::uniform_real_distribution<double> uniform(-1.0, 1.0);
  for (double size : {1.0e-9, 1.0e-4, 1.0e-2, 0.3, 0.9, 3.0}) {
    for (int sample = 0; sample < 200; sample++) {
      const Mat3 R = random_rotation(random);
      const Vec3 values = size * Vec3(uniform(random), uniform(random), uniform(random)) +
          Vec3::Constant(0.2 * uniform(random));
      const Mat3 z = R * values.asDiagonal() * R.transpose();
      const Mat3 exact = R * Vec3(values.array().exp()).asDiagonal() * R.transpose();
      const Mat3 computed = exp_symmetric(z);
      EXPECT_LT((computed - exact).norm(), 4.0e-15 * exact.norm()) << "size " << size;
      EXPECT_LT((log_spd(computed) - z).norm(), 1.0e-14 * (1.0 + z.norm())) << "size " << size;
    }
  }
}

// a tensor that is not positive definite has no logarithm: NaN, not a silent number
TEST(SymmetricFunctions, LogOfIndefiniteIsNaN)
{
  const Mat3 b = Vec3(1.0, 1.0, -0.5).asDiagonal();
  EXPECT_TRUE(std::isnan(log_spd(b)(2, 2)));
}
