// Unit tests for src/CSPH/csph_convected.h: the fit of current offsets to rest offsets with given
// weights, the absorption of its affine part (after which the fit is exactly the identity and
// the residuals are least-squares orthogonal), its exactness for affine motion, and the
// forgetting of residuals and weights, in 2-D and 3-D with random clouds and weights.

#include "csph_convected.h"

#include <gtest/gtest.h>

#include <random>
#include <vector>

using CSPH::ActiveDims;
using CSPH::Mat3;
using CSPH::Vec3;

namespace {

struct Row {
  ActiveDims active;
  std::vector<Vec3> rest, offsets, gradients;
  std::vector<double> weights;
};

// n partners around a particle: rest offsets in the unit ball, weights in [0.2, 1], current
// offsets an affine map of the rest offsets plus a non-affine residual of size `noise`
Row random_row(int dimension, int n, const Mat3 &map, double noise, unsigned seed)
{
  std::mt19937 rng(seed);
  std::uniform_real_distribution<double> unit(-1.0, 1.0), weight(0.2, 1.0);
  Row row{ActiveDims(true, dimension > 1, dimension > 2), {}, {}, {}, {}};
  for (int k = 0; k < n; k++) {
    const Vec3 R = row.active.project(Vec3(unit(rng), unit(rng), unit(rng)));
    const Vec3 r = row.active.project(noise * Vec3(unit(rng), unit(rng), unit(rng)));
    row.rest.push_back(R);
    row.offsets.push_back(row.active.project(map * R) + r);
    row.weights.push_back(weight(rng));
  }
  row.gradients.resize(n);
  return row;
}

Mat3 random_map(int dimension, unsigned seed)
{
  std::mt19937 rng(seed);
  std::uniform_real_distribution<double> unit(-0.3, 0.3);
  Mat3 A = Mat3::Identity();
  for (int a = 0; a < dimension; a++)
    for (int b = 0; b < dimension; b++) A(a, b) += unit(rng);
  return A;
}

}    // namespace

// the fit with given weights reproduces every affine map exactly
TEST(Convected, FitIsExactForAffineOffsets)
{
  for (int dimension : {2, 3}) {
    const Mat3 A = random_map(dimension, 7 + dimension);
    Row row = random_row(dimension, 12, A, 0.0, 3);
    const CSPH::GradientFit fit = CSPH::weighted_fit(row.active, 12, row.rest.data(),
                                                     row.weights.data(), row.gradients.data());
    ASSERT_GT(fit.rcond, 1.0e-3);
    const Mat3 f = CSPH::fitted_gradient(row.active, 12, row.offsets.data(), row.gradients.data());
    Mat3 expected = A;
    for (int d = dimension; d < 3; d++) expected.row(d) = expected.col(d) = Vec3::Unit(d);
    EXPECT_LT((f - expected).norm(), 1.0e-12) << dimension << "-D";
  }
}

// after the absorption the fit of the current offsets is the identity, the residuals are
// orthogonal to the rest offsets in the weighted sense, and the absorbed A is the fit before
TEST(Convected, AbsorptionMakesTheFitTheIdentity)
{
  for (int dimension : {2, 3}) {
    const Mat3 map = random_map(dimension, 11 + dimension);
    Row row = random_row(dimension, 15, map, 0.05, 5);
    CSPH::weighted_fit(row.active, 15, row.rest.data(), row.weights.data(), row.gradients.data());
    const Mat3 before =
        CSPH::fitted_gradient(row.active, 15, row.offsets.data(), row.gradients.data());
    Mat3 absorbed;
    const CSPH::GradientFit fit =
        CSPH::absorb_affine_part(row.active, 15, row.offsets.data(), row.weights.data(),
                                 row.rest.data(), row.gradients.data(), absorbed);
    ASSERT_GT(fit.rcond, 1.0e-3);
    EXPECT_LT((absorbed - before).norm(), 1.0e-12);
    const Mat3 after =
        CSPH::fitted_gradient(row.active, 15, row.offsets.data(), row.gradients.data());
    EXPECT_LT((after - Mat3::Identity()).norm(), 1.0e-12) << dimension << "-D";
    Mat3 orthogonality = Mat3::Zero();
    for (int k = 0; k < 15; k++)
      orthogonality += row.weights[k] * (row.offsets[k] - row.rest[k]) * row.rest[k].transpose();
    EXPECT_LT(orthogonality.norm(), 1.0e-12) << dimension << "-D";
    // the residuals that stay are those of the first fit: nothing non-affine is forgiven
    double residual = 0.0;
    for (int k = 0; k < 15; k++) residual += (row.offsets[k] - row.rest[k]).norm();
    EXPECT_GT(residual, 15 * 0.005);
  }
}

// forgetting scales the residuals by `keep` (0: the rest offsets become the current ones), the
// second absorption can only lower what remains (it is the least-squares fit of what keep
// leaves, for which A = I gives keep^2 of it), and the fit stays the identity
TEST(Convected, ForgettingScalesTheResiduals)
{
  for (const double keep : {0.0, 0.4, 1.0}) {
    Row row = random_row(3, 14, random_map(3, 17), 0.05, 9);
    Mat3 absorbed;
    CSPH::GradientFit fit =
        CSPH::absorb_affine_part(row.active, 14, row.offsets.data(), row.weights.data(),
                                 row.rest.data(), row.gradients.data(), absorbed);
    const auto [before, after] =
        CSPH::forget_residuals(row.active, 14, row.offsets.data(), row.weights.data(), keep,
                               row.rest.data(), row.gradients.data(), fit, absorbed);
    EXPECT_LE(after, keep * keep * before * (1.0 + 1.0e-12) + 1.0e-24) << keep;
    EXPECT_GT(after, 0.9 * keep * keep * before) << keep;
    const Mat3 f = CSPH::fitted_gradient(row.active, 14, row.offsets.data(), row.gradients.data());
    EXPECT_LT((f - Mat3::Identity()).norm(), 1.0e-12) << keep;
  }
}

// forgetting the weights blends them toward the renewed ones by `keep` (1: as they were, 0: the
// renewed ones), and the fit with the blended weights stays exact for affine offsets; a blend
// whose fit would be ill-conditioned (the renewed weights on one partner alone) is refused and
// leaves the weights as they were
TEST(Convected, ForgettingBlendsTheWeights)
{
  const Mat3 map = random_map(3, 23);
  for (const double keep : {0.0, 0.3, 1.0}) {
    Row row = random_row(3, 14, map, 0.0, 13);
    std::vector<double> renewed(14), scratch(14);
    for (int k = 0; k < 14; k++) renewed[k] = 0.5 + 0.03 * k;
    const std::vector<double> lagged = row.weights;
    ASSERT_TRUE(CSPH::forget_weights(row.active, 14, row.rest.data(), renewed.data(), keep, 1e-2,
                                     row.weights.data(), scratch.data(), row.gradients.data()));
    for (int k = 0; k < 14; k++)
      EXPECT_NEAR(row.weights[k], keep * lagged[k] + (1.0 - keep) * renewed[k], 1e-15) << keep;
    CSPH::weighted_fit(row.active, 14, row.rest.data(), row.weights.data(), row.gradients.data());
    const Mat3 f = CSPH::fitted_gradient(row.active, 14, row.offsets.data(), row.gradients.data());
    EXPECT_LT((f - map).norm(), 1.0e-12) << keep;
  }
  Row row = random_row(3, 14, map, 0.0, 13);
  std::vector<double> renewed(14, 0.0), scratch(14);
  renewed[3] = 1.0;
  const std::vector<double> lagged = row.weights;
  EXPECT_FALSE(CSPH::forget_weights(row.active, 14, row.rest.data(), renewed.data(), 0.0, 1e-2,
                                    row.weights.data(), scratch.data(), row.gradients.data()));
  EXPECT_EQ(row.weights, lagged);
}
