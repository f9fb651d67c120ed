// Unit tests for src/CSPH/csph_correction.h: kernel gradient, Bonet-Kulasegaram corrected
// gradient weights (with the implied self weight) and the linear kernel correction, on randomly
// perturbed lattice blocks in 1-D, 2-D and 3-D, at interior, face and corner particles.

#include "csph_correction.h"
#include "csph_test_params.h"

#include <gtest/gtest.h>

#include <Eigen/Geometry>

#include <cmath>
#include <random>
#include <string>
#include <tuple>
#include <vector>

using CSPH::ActiveDims;
using CSPH::Kernel;
using CSPH::KernelType;
using CSPH::Mat3;
using CSPH::Vec3;

using namespace CSPHTestCloud;

namespace {

struct Weights {
  Neighbourhood nb;
  std::vector<Vec3> G;
  Vec3 self = Vec3::Zero();
  double rcond = 0.0;
};

Weights weights_at(const Kernel &kernel, const Cloud &c, int j, double support)
{
  Weights w;
  w.nb = partners(c, j, support);
  w.G.resize(w.nb.size());
  w.rcond = CSPH::corrected_gradient_weights(kernel, support, c.active, w.nb.size(),
                                             w.nb.offset.data(), w.nb.volume.data(), w.G.data());
  w.self = CSPH::self_weight(w.nb.size(), w.G.data());
  return w;
}

class CorrectionTest : public ::testing::TestWithParam<std::tuple<KernelType, int>> {
 protected:
  KernelType type() const { return std::get<0>(GetParam()); }
  int dim() const { return std::get<1>(GetParam()); }
  Kernel kernel() const { return Kernel(type(), dim()); }
  ActiveDims active() const { return active_for(dim()); }
  static constexpr int N = 6;
  static constexpr double DX = 0.37;    // deliberately not 1, to expose unit errors
  static constexpr double SUPPORT = 2.0 * DX;
  static constexpr double PERTURB = 0.2;
  static constexpr unsigned SEED = 20240611u;
  Cloud cloud() const { return make_cloud(active(), N, DX, PERTURB, SEED + dim()); }
};

}    // namespace

// ---------------------------------------------------------------------------------------------
// kernel_gradient

TEST(KernelGradient, MatchesFiniteDifferenceAndPointsTowardsPartner)
{
  std::mt19937 gen(7);
  for (KernelType t : {KernelType::CUBIC_SPLINE, KernelType::WENDLAND_C2}) {
    const Kernel k(t, 3);
    const double R = 1.1;
    for (int s = 0; s < 50; ++s) {
      Vec3 d = 0.95 * R * random_vector(gen) / std::sqrt(3.0);    // |d| < R
      if (d.norm() < 1e-3) continue;
      const Vec3 g = CSPH::kernel_gradient(k, d, R);
      // gradient of x -> W(|x - x_k|) at x_j, d = x_k - x_j, i.e. of e -> W(|d - e|) at e = 0
      Vec3 fd;
      const double h = 1e-6;
      for (int b = 0; b < 3; ++b) {
        Vec3 e = Vec3::Zero();
        e[b] = h;
        fd[b] = (k.value((d - e).norm(), R) - k.value((d + e).norm(), R)) / (2.0 * h);
      }
      EXPECT_LT((g - fd).norm(), 1e-6 * (1.0 + g.norm()))
          << type_name(t) << " d = " << d.transpose();
      EXPECT_GT(g.dot(d), 0.0);    // W' < 0: points from j towards k
      EXPECT_LT(g.cross(d).norm(), 1e-12 * g.norm() * d.norm());    // radial
    }
    EXPECT_EQ(CSPH::kernel_gradient(k, Vec3::Zero(), R), Vec3::Zero());
    EXPECT_EQ(CSPH::kernel_gradient(k, Vec3(R, 0, 0), R), Vec3::Zero());
  }
}

TEST(ActiveDimsTest, ProjectionAndHeldIdentity)
{
  const ActiveDims a(true, false, true);
  EXPECT_EQ(a.count(), 2);
  EXPECT_TRUE(a[0]);
  EXPECT_FALSE(a[1]);
  EXPECT_TRUE(a[2]);
  EXPECT_EQ(a.project(Vec3(1, 2, 3)), Vec3(1, 0, 3));
  EXPECT_EQ(a.held_identity(), Mat3(Vec3(0, 1, 0).asDiagonal()));
  EXPECT_EQ(ActiveDims().count(), 3);
  EXPECT_EQ(ActiveDims().held_identity(), Mat3::Zero());
}

// ---------------------------------------------------------------------------------------------
// corrected gradient weights

TEST_P(CorrectionTest, ZeroAndFirstMomentIdentities)
{
  const Kernel k = kernel();
  const Cloud c = cloud();
  const Mat3 I = active_identity(c.active);
  for (const Site &s : sites(dim())) {
    SCOPED_TRACE(s.name);
    const int j = c.index(s.i, s.j, s.k);
    const Weights w = weights_at(k, c, j, SUPPORT);
    ASSERT_GE(w.nb.size(), dim());
    EXPECT_GT(w.rcond, 0.0);
    EXPECT_LE(w.rcond, 1.0);

    // sum_k G_jk over all k including the self weight is zero
    Vec3 sum = w.self;
    for (const Vec3 &g : w.G) sum += g;
    EXPECT_LT(sum.norm(), 1e-12 / DX);

    // sum_k (x_k - x_j) (x) G_jk = I on the active directions
    Mat3 first = Mat3::Zero();
    for (int n = 0; n < w.nb.size(); ++n) first += w.nb.offset[n] * w.G[n].transpose();
    EXPECT_LT((first - I).norm(), 1e-12) << first;

    // same in absolute positions, which needs the self weight: sum_k x_k (x) G_jk = I
    Mat3 absolute = c.active.project(c.x[j]) * w.self.transpose();
    for (int n = 0; n < w.nb.size(); ++n)
      absolute += c.active.project(c.x[w.nb.index[n]]) * w.G[n].transpose();
    EXPECT_LT((absolute - I).norm(), 1e-11) << absolute;
  }
}

TEST_P(CorrectionTest, LinearFieldGradientIsExact)
{
  const Kernel k = kernel();
  const Cloud c = cloud();
  std::mt19937 gen(99 + dim());
  const Mat3 A = random_matrix(gen);
  const Vec3 b = random_vector(gen);
  // the field only varies along active directions; its gradient there is A restricted to them
  const Mat3 expected = A * active_identity(c.active);
  auto u = [&](int p) {
    return Vec3(A * c.active.project(c.x[p]) + b);
  };
  for (const Site &s : sites(dim())) {
    SCOPED_TRACE(s.name);
    const int j = c.index(s.i, s.j, s.k);
    const Weights w = weights_at(k, c, j, SUPPORT);
    Mat3 grad = u(j) * w.self.transpose();
    Mat3 grad_diff = Mat3::Zero();
    for (int n = 0; n < w.nb.size(); ++n) {
      grad += u(w.nb.index[n]) * w.G[n].transpose();
      grad_diff += (u(w.nb.index[n]) - u(j)) * w.G[n].transpose();
    }
    EXPECT_LT((grad - expected).norm(), 1e-11 * (1.0 + A.norm())) << grad << "\nvs\n" << expected;
    EXPECT_LT((grad_diff - expected).norm(), 1e-12 * (1.0 + A.norm()));
  }
}

TEST_P(CorrectionTest, HeldDirectionsGetNoWeight)
{
  const Kernel k = kernel();
  const Cloud c = cloud();
  for (const Site &s : sites(dim())) {
    SCOPED_TRACE(s.name);
    const Weights w = weights_at(k, c, c.index(s.i, s.j, s.k), SUPPORT);
    for (const Vec3 &g : w.G)
      for (int d = 0; d < 3; ++d)
        if (!c.active[d]) { EXPECT_EQ(g[d], 0.0); }
  }
}

TEST_P(CorrectionTest, InvariantToVolumeScaleAndCovariantToLengthScale)
{
  // G_jk = V_k L_j grad phi_k is invariant to a common factor on the volumes; scaling all
  // lengths (offsets, support, volumes ~ length^d) by s scales G by 1/s and leaves the
  // (dimensionless) reciprocal condition unchanged.
  const Kernel k = kernel();
  const Cloud c = cloud();
  const double s = 3.7;
  for (const Site &site : sites(dim())) {
    SCOPED_TRACE(site.name);
    const Weights w = weights_at(k, c, c.index(site.i, site.j, site.k), SUPPORT);
    const int m = w.nb.size();

    std::vector<double> V2(w.nb.volume);
    for (double &v : V2) v *= 5.0;
    std::vector<Vec3> G2(m);
    const double r2 = CSPH::corrected_gradient_weights(k, SUPPORT, c.active, m, w.nb.offset.data(),
                                                       V2.data(), G2.data());
    // In 1-D and 2-D the correction matrix carries an identity block on the held directions,
    // so its condition number depends on the absolute scale of the volumes; only in 3-D is the
    // reciprocal condition invariant to a common volume factor.
    if (dim() == 3) { EXPECT_NEAR(r2, w.rcond, 1e-12); }
    EXPECT_GT(r2, 0.0);

    std::vector<Vec3> d3(w.nb.offset);
    std::vector<double> V3(w.nb.volume);
    for (auto &d : d3) d *= s;
    for (double &v : V3) v *= std::pow(s, dim());
    std::vector<Vec3> G3(m);
    const double r3 = CSPH::corrected_gradient_weights(k, s * SUPPORT, c.active, m, d3.data(),
                                                       V3.data(), G3.data());
    EXPECT_NEAR(r3, w.rcond, 1e-12);
    for (int n = 0; n < m; ++n) {
      EXPECT_LT((G2[n] - w.G[n]).norm(), 1e-12 * w.G[n].norm() + 1e-14);
      EXPECT_LT((s * G3[n] - w.G[n]).norm(), 1e-12 * w.G[n].norm() + 1e-14);
    }
  }
}

TEST_P(CorrectionTest, UnperturbedInteriorHasZeroSelfWeight)
{
  // on a regular lattice the neighbourhood of an interior particle is point symmetric, so the
  // weights of opposite partners cancel and the self weight vanishes
  const Kernel k = kernel();
  Cloud cu = make_cloud(active(), N, DX, 0.0, SEED);
  for (double &v : cu.volume) v = std::pow(DX, dim());
  const Site s = sites(dim())[0];
  const Weights w = weights_at(k, cu, cu.index(s.i, s.j, s.k), SUPPORT);
  EXPECT_GT(w.rcond, 0.0);
  EXPECT_LT(w.self.norm(), 1e-12 / DX);
}

INSTANTIATE_TEST_SUITE_P(AllKernelsAndDims, CorrectionTest, all_kernels_and_dims(),
                         kernel_and_dim_name);

TEST(CorrectedGradient, RotationCovariant3D)
{
  // rotating the neighbourhood rotates the weights: G(Q d) = Q G(d)
  const Kernel k(KernelType::CUBIC_SPLINE, 3);
  const ActiveDims a;
  const Cloud c = make_cloud(a, 6, 1.0, 0.2, 4242u);
  std::mt19937 gen(5);
  const Mat3 Q = random_rotation(gen);
  for (const Site &s : sites(3)) {
    SCOPED_TRACE(s.name);
    const Weights w = weights_at(k, c, c.index(s.i, s.j, s.k), 2.0);
    const int m = w.nb.size();
    std::vector<Vec3> d(m), G(m);
    for (int n = 0; n < m; ++n) d[n] = Q * w.nb.offset[n];
    const double r =
        CSPH::corrected_gradient_weights(k, 2.0, a, m, d.data(), w.nb.volume.data(), G.data());
    EXPECT_NEAR(r, w.rcond, 1e-12);
    for (int n = 0; n < m; ++n) EXPECT_LT((G[n] - Q * w.G[n]).norm(), 1e-12 * (1 + w.G[n].norm()));
  }
}

TEST(CorrectedGradient, DegenerateNeighbourhoodsAreFlaggedSingular)
{
  const Kernel k3(KernelType::CUBIC_SPLINE, 3);
  const Kernel k2(KernelType::CUBIC_SPLINE, 2);
  const double R = 2.0;
  std::mt19937 gen(11);
  const Vec3 e = random_vector(gen).normalized();
  Vec3 f = random_vector(gen);
  f = (f - f.dot(e) * e).normalized();    // e, f orthonormal, spanning a generic plane

  // all partners on a line through the particle, in 3-D
  {
    std::vector<Vec3> d{-1.5 * e, -0.8 * e, 0.6 * e, 1.1 * e, 1.7 * e};
    std::vector<double> V(d.size(), 1.0);
    std::vector<Vec3> G(d.size());
    const double r = CSPH::corrected_gradient_weights(k3, R, ActiveDims(), int(d.size()), d.data(),
                                                      V.data(), G.data());
    EXPECT_LT(r, 1e-8) << "collinear 3-D";
    EXPECT_GE(r, 0.0);
  }
  // all partners on the x axis (exactly rank one)
  {
    std::vector<Vec3> d{Vec3(-1, 0, 0), Vec3(0.9, 0, 0), Vec3(1.4, 0, 0)};
    std::vector<double> V(d.size(), 1.0);
    std::vector<Vec3> G(d.size());
    const double r = CSPH::corrected_gradient_weights(k3, R, ActiveDims(), int(d.size()), d.data(),
                                                      V.data(), G.data());
    EXPECT_LT(r, 1e-8) << "axis-collinear 3-D";
  }
  // all partners in a plane, in 3-D
  {
    std::vector<Vec3> d;
    for (int n = 0; n < 12; ++n) {
      const double phi = 0.5 + n * 0.523, rr = 0.5 + 0.1 * n;
      d.push_back(rr * (std::cos(phi) * e + std::sin(phi) * f));
    }
    std::vector<double> V(d.size(), 1.0);
    std::vector<Vec3> G(d.size());
    const double r = CSPH::corrected_gradient_weights(k3, R, ActiveDims(), int(d.size()), d.data(),
                                                      V.data(), G.data());
    EXPECT_LT(r, 1e-8) << "coplanar 3-D";
  }
  // all partners on a line in 2-D
  {
    Vec3 e2(0.6, 0.8, 0.0);
    std::vector<Vec3> d{-1.2 * e2, 0.7 * e2, 1.5 * e2};
    std::vector<double> V(d.size(), 1.0);
    std::vector<Vec3> G(d.size());
    const double r = CSPH::corrected_gradient_weights(k2, R, ActiveDims(true, true, false),
                                                      int(d.size()), d.data(), V.data(), G.data());
    EXPECT_LT(r, 1e-8) << "collinear 2-D";
  }
  // no partners at all
  {
    Vec3 G[1];
    EXPECT_LT(CSPH::corrected_gradient_weights(k3, R, ActiveDims(), 0, nullptr, nullptr, G), 1e-8);
  }
  // a single one-sided partner is enough in 1-D (end of a bar), and the weight is exact
  {
    const Kernel k1(KernelType::CUBIC_SPLINE, 1);
    Vec3 d[1] = {Vec3(0.9, 0, 0)};
    double V[1] = {1.0};
    Vec3 G[1];
    const double r =
        CSPH::corrected_gradient_weights(k1, R, ActiveDims(true, false, false), 1, d, V, G);
    EXPECT_GT(r, 0.0);
    EXPECT_NEAR(G[0][0], 1.0 / 0.9, 1e-13);    // (u_k - u_j) G = du/dx exactly for linear u
  }
}

// ---------------------------------------------------------------------------------------------
// kernel (alpha, beta) correction

namespace {

// evaluation at point xe; all particles within the support, offsets d_i = xe - x_i
struct Evaluation {
  std::vector<int> index;
  std::vector<Vec3> offset;
  std::vector<double> volume;
  CSPH::KernelCorrection kc;
};

Evaluation evaluate_at(const Kernel &k, const Cloud &c, const Vec3 &xe, double support)
{
  Evaluation e;
  for (int i = 0; i < int(c.x.size()); ++i) {
    const Vec3 d = c.active.project(xe - c.x[i]);
    if (d.norm() >= support) continue;
    e.index.push_back(i);
    e.offset.push_back(d);
    e.volume.push_back(c.volume[i]);
  }
  e.kc = CSPH::kernel_correction(k, support, c.active, int(e.index.size()), e.offset.data(),
                                 e.volume.data());
  return e;
}

}    // namespace

TEST_P(CorrectionTest, KernelCorrectionReproducesConstantAndLinearFields)
{
  const Kernel k = kernel();
  const Cloud c = cloud();
  std::mt19937 gen(321 + dim());
  const Mat3 A = random_matrix(gen);
  const Vec3 b = random_vector(gen);
  const double c0 = 2.75;
  auto u = [&](const Vec3 &x) {
    return Vec3(A * c.active.project(x) + b);
  };

  std::vector<std::pair<std::string, Vec3>> points;
  for (const Site &s : sites(dim())) {
    const Vec3 xp = c.x[c.index(s.i, s.j, s.k)];
    points.emplace_back(std::string(s.name) + " particle", xp);    // self included, d = 0
    // a point off the particles, inside the block
    points.emplace_back(std::string(s.name) + " off-particle",
                        xp + c.active.project(Vec3(0.31, 0.17, 0.23) * DX));
  }
  for (const auto &pt : points) {
    SCOPED_TRACE(pt.first);
    const Evaluation e = evaluate_at(k, c, pt.second, SUPPORT);
    ASSERT_GT(e.kc.rcond, 0.0);
    double sum_const = 0.0;
    Vec3 sum_lin = Vec3::Zero();
    Vec3 first_moment = Vec3::Zero();
    for (int n = 0; n < int(e.index.size()); ++n) {
      const double W = k.value(e.offset[n].norm(), SUPPORT);
      const double N = e.volume[n] * e.kc.weight(e.offset[n], W);
      sum_const += N * c0;
      sum_lin += N * u(c.x[e.index[n]]);
      first_moment += N * e.offset[n];
    }
    EXPECT_NEAR(sum_const, c0, 1e-12 * c0);
    EXPECT_LT((sum_lin - u(pt.second)).norm(), 1e-12 * (1.0 + A.norm() + b.norm()));
    EXPECT_LT(first_moment.norm(), 1e-13);
    for (int d = 0; d < 3; ++d)
      if (!c.active[d]) { EXPECT_EQ(e.kc.beta[d], 0.0); }
  }
}

TEST_P(CorrectionTest, KernelCorrectionOnSymmetricLatticeIsShepard)
{
  // point-symmetric neighbourhood: beta = 0 and alpha = 1 / sum V W
  const Kernel k = kernel();
  Cloud c = make_cloud(active(), N, DX, 0.0, SEED);
  for (double &v : c.volume) v = std::pow(DX, dim());
  const Site s = sites(dim())[0];
  const Evaluation e = evaluate_at(k, c, c.x[c.index(s.i, s.j, s.k)], SUPPORT);
  EXPECT_LT(e.kc.beta.norm(), 1e-12 / DX);
  double sum = 0.0;
  for (int n = 0; n < int(e.index.size()); ++n)
    sum += e.volume[n] * k.value(e.offset[n].norm(), SUPPORT);
  EXPECT_NEAR(e.kc.alpha, 1.0 / sum, 1e-12 / sum);
}
