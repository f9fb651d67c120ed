// Unit tests for src/CSPH/csph_hessian.h: kernel Hessian, linearly corrected Hessian weights
// (Vidal, Bonet & Huerta 2007, difference form with the implied self weight) and the
// eta-stabilised gradient weights, on randomly perturbed and regular lattice blocks in 1-D, 2-D
// and 3-D, at interior, face and corner particles. See docs/method.md section 2 item 5, section 5
// and Appendix A.

#include "csph_hessian.h"
#include "csph_test_params.h"

#include <gtest/gtest.h>

#include <Eigen/Geometry>

#include <algorithm>
#include <cmath>
#include <cstdio>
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

// regular lattice with uniform volumes dx^d (the quadrature of the kernel integrals)
Cloud make_lattice(const ActiveDims &active, int n, double dx)
{
  Cloud c = make_cloud(active, n, dx, 0.0, 1u);
  for (double &v : c.volume) v = std::pow(dx, active.count());
  return c;
}

// corrected Hessian weights Hhat_jk of particle j (k != j) and the implied self weight
struct HessianWeights {
  Neighbourhood nb;
  std::vector<Mat3> H;
  Mat3 self = Mat3::Zero();
  double rcond = 0.0;
};

HessianWeights hessian_at(const Kernel &kernel, const Cloud &c, int j, double support)
{
  HessianWeights w;
  w.nb = partners(c, j, support);
  w.H.resize(std::max(1, w.nb.size()));
  w.rcond = CSPH::corrected_hessian_weights(kernel, support, c.active, w.nb.size(),
                                            w.nb.offset.data(), w.nb.volume.data(), w.H.data());
  w.H.resize(w.nb.size());
  for (const Mat3 &h : w.H) w.self -= h;
  return w;
}

// corrected gradient weights G_jk of particle j (k != j), same neighbourhood
struct GradientWeights {
  Neighbourhood nb;
  std::vector<Vec3> G;
  Vec3 self = Vec3::Zero();
  double rcond = 0.0;
};

GradientWeights gradient_at(const Kernel &kernel, const Cloud &c, int j, double support)
{
  GradientWeights w;
  w.nb = partners(c, j, support);
  w.G.resize(std::max(1, w.nb.size()));
  w.rcond = CSPH::corrected_gradient_weights(kernel, support, c.active, w.nb.size(),
                                             w.nb.offset.data(), w.nb.volume.data(), w.G.data());
  w.G.resize(w.nb.size());
  w.self = CSPH::self_weight(w.nb.size(), w.G.data());
  return w;
}

// the natural size of the sums sum_k Hhat_jk (x) (x_k - x_j): round-off is relative to this
double first_moment_scale(const HessianWeights &w)
{
  double s = 0.0;
  for (int n = 0; n < w.nb.size(); ++n) s += w.H[n].norm() * w.nb.offset[n].norm();
  return s;
}

double weight_scale(const HessianWeights &w)
{
  double s = 0.0;
  for (const Mat3 &h : w.H) s += h.norm();
  return s;
}

class HessianTest : public ::testing::TestWithParam<std::tuple<KernelType, int>> {
 protected:
  KernelType type() const { return std::get<0>(GetParam()); }
  int dim() const { return std::get<1>(GetParam()); }
  Kernel kernel() const { return Kernel(type(), dim()); }
  ActiveDims active() const { return active_for(dim()); }
  static constexpr int N = 6;
  static constexpr double DX = 0.37;    // deliberately not 1, to expose unit errors
  static constexpr double SUPPORT = 2.0 * DX;
  static constexpr double PERTURB = 0.2;
  static constexpr double ETA = 0.3;
  static constexpr unsigned SEED = 20240612u;
  Cloud cloud() const { return make_cloud(active(), N, DX, PERTURB, SEED + dim()); }
  // stabilisation vector: the spacing in each active direction (method.md 5.2, option A)
  Vec3 h_vector() const { return active().project(DX * Vec3(1.0, 1.0, 1.0)); }
};

}    // namespace

// ---------------------------------------------------------------------------------------------
// kernel_hessian

TEST(KernelHessian, MatchesFiniteDifferenceOfKernelGradient)
{
  std::mt19937 gen(17);
  for (KernelType t : {KernelType::CUBIC_SPLINE, KernelType::WENDLAND_C2})
    for (int dim = 1; dim <= 3; ++dim) {
      const Kernel k(t, dim);
      const ActiveDims a = active_for(dim);
      const double R = 1.3;
      // natural size of the Hessian: norm / R^(d+2), W'' ~ 10 of that
      const double scale = k.deriv2(0.0, R);
      int tested = 0;
      for (int s = 0; s < 60; ++s) {
        Vec3 d = a.project(R * random_vector(gen));
        const double r = d.norm();
        // stay clear of r = 0 (only C0 for W''), of the support edge and of the cubic spline's
        // W''' jump at r = R/2, where a central difference loses its second order
        if (r < 0.02 * R || r > 0.98 * R || std::abs(r - 0.5 * R) < 0.02 * R) continue;
        ++tested;
        const Mat3 H = CSPH::kernel_hessian(k, d, R);
        // Hessian of x -> W(|x - x_k|) at x_j, d = x_k - x_j: column b is the derivative of the
        // gradient along e_b, which moves x_j by +e and d by -e
        Mat3 fd = Mat3::Zero();
        const double step = 1e-5 * R;
        for (int b = 0; b < 3; ++b) {
          if (!a[b]) continue;
          Vec3 e = Vec3::Zero();
          e[b] = step;
          fd.col(b) = (CSPH::kernel_gradient(k, d - e, R) - CSPH::kernel_gradient(k, d + e, R)) /
              (2.0 * step);
        }
        const Mat3 P = active_identity(a);
        EXPECT_LT((P * H * P - fd).norm(), 1e-6 * std::abs(scale))
            << type_name(t) << " " << dim << "-D, d = " << d.transpose() << "\n"
            << H << "\nvs finite difference\n"
            << fd;
        EXPECT_EQ(H, H.transpose());
        // radial / tangential structure: H n = W'' n, H t = (W'/r) t for t orthogonal to n
        const Vec3 n = d / r;
        EXPECT_LT((H * n - k.deriv2(r, R) * n).norm(), 1e-12 * std::abs(scale));
        Vec3 tang = n.unitOrthogonal();
        EXPECT_LT((H * tang - (k.deriv(r, R) / r) * tang).norm(), 1e-12 * std::abs(scale));
      }
      EXPECT_GT(tested, 20);
    }
}

TEST(KernelHessian, FullThreeDimensionalFiniteDifference)
{
  // in 3-D every component, including the tangential (W'/r) ones, against a finite difference
  std::mt19937 gen(23);
  for (KernelType t : {KernelType::CUBIC_SPLINE, KernelType::WENDLAND_C2}) {
    const Kernel k(t, 3);
    const double R = 0.74;
    for (const Vec3 &d0 : {Vec3(0.3, 0.0, 0.0), Vec3(0.1, -0.2, 0.25), Vec3(-0.5, 0.3, 0.1),
                           Vec3(0.05, 0.04, -0.03), Vec3(0.0, 0.0, -0.6)}) {
      const Vec3 d = d0 + 1e-3 * random_vector(gen);
      const Mat3 H = CSPH::kernel_hessian(k, d, R);
      Mat3 fd;
      const double step = 1e-5 * R;
      for (int b = 0; b < 3; ++b) {
        Vec3 e = Vec3::Zero();
        e[b] = step;
        fd.col(b) = (CSPH::kernel_gradient(k, d - e, R) - CSPH::kernel_gradient(k, d + e, R)) /
            (2.0 * step);
      }
      EXPECT_LT((H - fd).norm(), 1e-6 * std::abs(k.deriv2(0.0, R)))
          << type_name(t) << " d = " << d.transpose() << "\n"
          << H << "\nvs\n"
          << fd;
      EXPECT_EQ(H, H.transpose());
      // the trace is the 3-D Laplacian W'' + 2 W'/r
      const double r = d.norm();
      EXPECT_NEAR(H.trace(), k.deriv2(r, R) + 2.0 * k.deriv(r, R) / r,
                  1e-12 * std::abs(k.deriv2(0.0, R)));
    }
  }
}

TEST(KernelHessian, ZeroAtOriginAndOutsideSupport)
{
  for (KernelType t : {KernelType::CUBIC_SPLINE, KernelType::WENDLAND_C2})
    for (int dim = 1; dim <= 3; ++dim) {
      const Kernel k(t, dim);
      const double R = 0.74;
      EXPECT_EQ(CSPH::kernel_hessian(k, Vec3::Zero(), R), Mat3::Zero());
      EXPECT_EQ(CSPH::kernel_hessian(k, Vec3(R, 0, 0), R), Mat3::Zero());
      EXPECT_EQ(CSPH::kernel_hessian(k, Vec3(0, 0, -R), R), Mat3::Zero());
      EXPECT_EQ(CSPH::kernel_hessian(k, Vec3(0.6, 0.6, 0.2), R), Mat3::Zero());
      EXPECT_EQ(CSPH::kernel_hessian(k, Vec3(3.0, -2.0, 1.0), R), Mat3::Zero());
      // but not zero just inside the support
      EXPECT_GT(CSPH::kernel_hessian(k, Vec3(0.9 * R, 0, 0), R).norm(), 0.0);
    }
}

// ---------------------------------------------------------------------------------------------
// corrected Hessian weights on perturbed clouds

TEST_P(HessianTest, FirstMomentVanishesSoLinearFieldsHaveZeroHessian)
{
  const Kernel k = kernel();
  const Cloud c = cloud();
  std::mt19937 gen(77 + dim());
  const Vec3 a = random_vector(gen);
  const double b = 0.83;
  auto u = [&](int p) {
    return a.dot(c.active.project(c.x[p])) + b;
  };
  for (const Site &s : sites(dim())) {
    SCOPED_TRACE(s.name);
    const int j = c.index(s.i, s.j, s.k);
    const HessianWeights w = hessian_at(k, c, j, SUPPORT);
    ASSERT_GE(w.nb.size(), dim());
    EXPECT_GT(w.rcond, 0.0);
    EXPECT_LE(w.rcond, 1.0);

    const double scale = first_moment_scale(w);
    ASSERT_GT(scale, 0.0);

    // sum_k Hhat_jk (x) (x_k - x_j) = 0, all 27 components
    for (int e = 0; e < 3; ++e) {
      Mat3 T = Mat3::Zero(), T_raw = Mat3::Zero();
      for (int n = 0; n < w.nb.size(); ++n) {
        T += w.nb.offset[n][e] * w.H[n];
        T_raw +=
            w.nb.offset[n][e] * w.nb.volume[n] * CSPH::kernel_hessian(k, w.nb.offset[n], SUPPORT);
      }
      EXPECT_LT(T.norm(), 1e-12 * scale) << "component e = " << e << "\n" << T;
      if (s.name != std::string("interior") && c.active[e]) {
        // at boundary particles the raw third moment is far from zero: the test bites
        EXPECT_GT(T_raw.norm(), 1e-3 * scale) << "e = " << e;
      }
    }

    // Hessian of a linear field, difference form and absolute form with the self weight
    Mat3 H_diff = Mat3::Zero();
    Mat3 H_abs = u(j) * w.self;
    for (int n = 0; n < w.nb.size(); ++n) {
      H_diff += (u(w.nb.index[n]) - u(j)) * w.H[n];
      H_abs += u(w.nb.index[n]) * w.H[n];
    }
    const double uscale = a.norm() * scale;
    EXPECT_LT(H_diff.norm(), 1e-12 * uscale) << H_diff;
    EXPECT_LT(H_abs.norm(), 1e-11 * (uscale + std::abs(b) * weight_scale(w))) << H_abs;
  }
}

TEST_P(HessianTest, WeightsAreSymmetric)
{
  const Kernel k = kernel();
  const Cloud c = cloud();
  for (const Site &s : sites(dim())) {
    SCOPED_TRACE(s.name);
    const HessianWeights w = hessian_at(k, c, c.index(s.i, s.j, s.k), SUPPORT);
    for (const Mat3 &h : w.H) EXPECT_LT((h - h.transpose()).norm(), 1e-13 * h.norm() + 1e-300);
    EXPECT_LT((w.self - w.self.transpose()).norm(), 1e-12 * w.self.norm() + 1e-300);
  }
}

TEST_P(HessianTest, ActiveBlockHasNoCouplingToHeldDirections)
{
  // offsets are projected, so the active/held cross components of every weight must vanish
  const Kernel k = kernel();
  const Cloud c = cloud();
  for (const Site &s : sites(dim())) {
    SCOPED_TRACE(s.name);
    const HessianWeights w = hessian_at(k, c, c.index(s.i, s.j, s.k), SUPPORT);
    for (const Mat3 &h : w.H)
      for (int a = 0; a < 3; ++a)
        for (int b = 0; b < 3; ++b)
          if (c.active[a] != c.active[b]) { EXPECT_EQ(h(a, b), 0.0); }
  }
}

// A held direction carries no deformation (ActiveDims, csph_correction.h), so the Hessian weights
// should be zero in the held-held block too, as the gradient weights are. They are not: the
// kernel Hessian W'' n n^T + (W'/r)(I - n n^T) puts W'/r on the held diagonal (the 3-D Hessian of
// the radial function instead of the 1-D/2-D one), and it survives the linear correction, so a
// quadratic field in the x-y plane gets H_zz ~ -0.5 of its Hessian in 2-D. Harmless only while the
// caller projects h onto the active directions. Enable when corrected_hessian_weights zeroes the
// held rows and columns.
TEST_P(HessianTest, HeldDirectionsGetNoWeight)
{
  const Kernel k = kernel();
  const Cloud c = cloud();
  for (const Site &s : sites(dim())) {
    SCOPED_TRACE(s.name);
    const HessianWeights w = hessian_at(k, c, c.index(s.i, s.j, s.k), SUPPORT);
    for (const Mat3 &h : w.H)
      for (int a = 0; a < 3; ++a)
        for (int b = 0; b < 3; ++b)
          if (!c.active[a] || !c.active[b]) {
            EXPECT_EQ(h(a, b), 0.0) << "(" << a << "," << b << ")";
          }
  }
}

TEST_P(HessianTest, CovariantToLengthScaleAndLinearInVolumes)
{
  // V_k Hphi_k ~ L^d / L^(d+2): scaling all lengths (offsets, support, volumes ~ length^d) by s
  // scales the weights by 1/s^2 and leaves the (dimensionless) reciprocal condition unchanged;
  // a common factor on the volumes scales the weights by that factor (the Hessian, unlike the
  // corrected gradient, depends on the normalisation) and leaves the condition unchanged.
  const Kernel k = kernel();
  const Cloud c = cloud();
  const double s = 3.7, f = 5.0;
  for (const Site &site : sites(dim())) {
    SCOPED_TRACE(site.name);
    const HessianWeights w = hessian_at(k, c, c.index(site.i, site.j, site.k), SUPPORT);
    const int m = w.nb.size();

    std::vector<Vec3> d2(w.nb.offset);
    std::vector<double> V2(w.nb.volume);
    for (auto &d : d2) d *= s;
    for (double &v : V2) v *= std::pow(s, dim());
    std::vector<Mat3> H2(m);
    const double r2 = CSPH::corrected_hessian_weights(k, s * SUPPORT, c.active, m, d2.data(),
                                                      V2.data(), H2.data());
    EXPECT_NEAR(r2, w.rcond, 1e-12);

    std::vector<double> V3(w.nb.volume);
    for (double &v : V3) v *= f;
    std::vector<Mat3> H3(m);
    const double r3 = CSPH::corrected_hessian_weights(k, SUPPORT, c.active, m, w.nb.offset.data(),
                                                      V3.data(), H3.data());
    EXPECT_NEAR(r3, w.rcond, 1e-12);

    for (int n = 0; n < m; ++n) {
      EXPECT_LT((s * s * H2[n] - w.H[n]).norm(), 1e-11 * w.H[n].norm() + 1e-14);
      EXPECT_LT((H3[n] - f * w.H[n]).norm(), 1e-11 * f * w.H[n].norm() + 1e-14);
    }
  }
}

TEST_P(HessianTest, UnperturbedInteriorNeedsNoCorrection)
{
  // on a point-symmetric neighbourhood the third moment vanishes, so A = 0 and the corrected
  // weights are the plain V_k Hphi_k
  const Kernel k = kernel();
  const Cloud c = make_lattice(active(), N, DX);
  const Site s = sites(dim())[0];
  const HessianWeights w = hessian_at(k, c, c.index(s.i, s.j, s.k), SUPPORT);
  EXPECT_GT(w.rcond, 0.0);
  const Mat3 P = active_identity(c.active);    // (the held block: see HeldDirectionsGetNoWeight)
  for (int n = 0; n < w.nb.size(); ++n) {
    const Mat3 raw = w.nb.volume[n] * CSPH::kernel_hessian(k, w.nb.offset[n], SUPPORT);
    EXPECT_LT((P * (w.H[n] - raw) * P).norm(), 1e-12 * weight_scale(w));
  }
}

INSTANTIATE_TEST_SUITE_P(AllKernelsAndDims, HessianTest, all_kernels_and_dims(),
                         kernel_and_dim_name);

TEST(CorrectedHessian, RotationCovariant3D)
{
  // rotating the neighbourhood rotates the weights: Hhat(Q d) = Q Hhat(d) Q^T
  const Kernel k(KernelType::CUBIC_SPLINE, 3);
  const ActiveDims a;
  const Cloud c = make_cloud(a, 6, 1.0, 0.2, 4243u);
  std::mt19937 gen(6);
  const Mat3 Q = random_rotation(gen);
  for (const Site &s : sites(3)) {
    SCOPED_TRACE(s.name);
    const HessianWeights w = hessian_at(k, c, c.index(s.i, s.j, s.k), 2.0);
    const int m = w.nb.size();
    std::vector<Vec3> d(m);
    std::vector<Mat3> H(m);
    for (int n = 0; n < m; ++n) d[n] = Q * w.nb.offset[n];
    const double r =
        CSPH::corrected_hessian_weights(k, 2.0, a, m, d.data(), w.nb.volume.data(), H.data());
    EXPECT_NEAR(r, w.rcond, 1e-12);
    for (int n = 0; n < m; ++n)
      EXPECT_LT((H[n] - Q * w.H[n] * Q.transpose()).norm(), 1e-12 * (1 + w.H[n].norm()));
  }
}

// ---------------------------------------------------------------------------------------------
// quadratic consistency on regular lattices (R = 2 spacing), method.md 1 item 2 and Appendix A

namespace {

// Hessian at particle j of u = x^T Q x / 2 + c^T x, in difference form
Mat3 quadratic_hessian(const Cloud &c, const HessianWeights &w, int j, const Mat3 &Q,
                       const Vec3 &lin)
{
  auto u = [&](int p) {
    const Vec3 x = c.active.project(c.x[p]);
    return 0.5 * x.dot(Q * x) + lin.dot(x);
  };
  Mat3 H = Mat3::Zero();
  for (int n = 0; n < w.nb.size(); ++n) H += (u(w.nb.index[n]) - u(j)) * w.H[n];
  return H;
}

}    // namespace

TEST(CorrectedHessian, OneDimensionalCubicSplineIsTheCompactSecondDifference)
{
  // V W''(spacing) = 1/spacing^2 for the normalised cubic spline with R = 2 spacing, so the
  // interior Hessian is (u_{j+1} - 2 u_j + u_{j-1}) / spacing^2: exact for quadratics and cubics
  const double dx = 0.37, R = 2.0 * dx;
  const Kernel k(KernelType::CUBIC_SPLINE, 1);
  const ActiveDims a(true, false, false);
  EXPECT_NEAR(dx * k.deriv2(dx, R), 1.0 / (dx * dx), 1e-12 / (dx * dx));
  const Cloud c = make_lattice(a, 8, dx);
  for (int j = 2; j <= 5; ++j) {
    const HessianWeights w = hessian_at(k, c, j, R);
    EXPECT_GT(w.rcond, 0.0);
    // nearest neighbours weigh 1/dx^2, the self weight -2/dx^2 (partners at 2 dx weigh nothing)
    for (int n = 0; n < w.nb.size(); ++n)
      if (std::abs(std::abs(w.nb.offset[n][0]) - dx) < 1e-9) {
        EXPECT_NEAR(w.H[n](0, 0), 1.0 / (dx * dx), 1e-10 / (dx * dx));
      }
    EXPECT_NEAR(w.self(0, 0), -2.0 / (dx * dx), 1e-10 / (dx * dx));

    Mat3 Q = Mat3::Zero();
    Q(0, 0) = 2.3;
    const Mat3 H = quadratic_hessian(c, w, j, Q, Vec3(-0.7, 0, 0));
    EXPECT_NEAR(H(0, 0), 2.3, 1e-10 * 2.3) << "j = " << j;
    // u = x^3: Hessian 6 x_j
    double H3 = 0.0;
    for (int n = 0; n < w.nb.size(); ++n)
      H3 += (std::pow(c.x[w.nb.index[n]][0], 3) - std::pow(c.x[j][0], 3)) * w.H[n](0, 0);
    EXPECT_NEAR(H3, 6.0 * c.x[j][0], 1e-10 * 6.0 * std::abs(c.x[j][0])) << "j = " << j;
  }
}

TEST(CorrectedHessian, LatticeQuadraticConsistency2D)
{
  // method.md Appendix A: interior ratio 0.99 in 2-D with R = 2 spacing
  const double dx = 0.37, R = 2.0 * dx;
  const Kernel k(KernelType::CUBIC_SPLINE, 2);
  const ActiveDims a(true, true, false);
  const Cloud c = make_lattice(a, 6, dx);
  const int j = c.index(3, 3, 0);
  const HessianWeights w = hessian_at(k, c, j, R);
  EXPECT_GT(w.rcond, 0.0);
  for (int d = 0; d < 2; ++d) {
    Mat3 Q = Mat3::Zero();
    Q(d, d) = 1.0;
    const Mat3 H = quadratic_hessian(c, w, j, Q, Vec3(0.4, -0.2, 0.0));
    EXPECT_GT(H(d, d), 0.9);
    EXPECT_LT(H(d, d), 1.2);
    EXPECT_LT(std::abs(H(1 - d, 1 - d)), 0.1);
    EXPECT_LT(std::abs(H(0, 1)), 1e-10);
  }
  Mat3 Q = Mat3::Zero();
  Q(0, 1) = Q(1, 0) = 1.0;    // u = x y
  const Mat3 H = quadratic_hessian(c, w, j, Q, Vec3::Zero());
  EXPECT_NEAR(H(0, 1), 1.0, 0.1);
  EXPECT_LT(std::abs(H(0, 0)) + std::abs(H(1, 1)), 1e-10);
}

TEST(CorrectedHessian, LatticeQuadraticConsistency3D)
{
  // method.md Appendix A: interior diagonal quadrature ratio about 1.07 in 3-D, R = 2 spacing
  const double dx = 0.37, R = 2.0 * dx;
  const Kernel k(KernelType::CUBIC_SPLINE, 3);
  const ActiveDims a;
  const Cloud c = make_lattice(a, 6, dx);
  const int j = c.index(3, 3, 3);
  const HessianWeights w = hessian_at(k, c, j, R);
  EXPECT_GT(w.rcond, 0.0);
  for (int d = 0; d < 3; ++d) {
    Mat3 Q = Mat3::Zero();
    Q(d, d) = 1.0;
    const Mat3 H = quadratic_hessian(c, w, j, Q, Vec3(0.4, -0.2, 0.9));
    const double ratio = H(d, d);
    if (d == 0)
      std::printf("[ info     ] 3-D lattice quadrature ratio H_xx / Q_xx = %.4f\n", ratio);
    EXPECT_GT(ratio, 0.9);
    EXPECT_LT(ratio, 1.2);
  }
  // a general symmetric Q: the Hessian is close to Q (componentwise within 20 % of |Q|)
  std::mt19937 gen(31);
  Mat3 Q = random_matrix(gen);
  Q = 0.5 * (Q + Q.transpose()).eval();
  const Mat3 H = quadratic_hessian(c, w, j, Q, random_vector(gen));
  EXPECT_LT((H - Q).norm(), 0.2 * Q.norm()) << H << "\nvs\n" << Q;
  EXPECT_LT((H - H.transpose()).norm(), 1e-12 * H.norm());
}

// ---------------------------------------------------------------------------------------------
// reciprocal condition

TEST(CorrectedHessian, DegenerateNeighbourhoodsAreFlaggedSingular)
{
  const Kernel k3(KernelType::CUBIC_SPLINE, 3);
  const Kernel k2(KernelType::CUBIC_SPLINE, 2);
  const double R = 2.0;
  std::mt19937 gen(12);
  const Vec3 e = random_vector(gen).normalized();
  Vec3 f = random_vector(gen);
  f = (f - f.dot(e) * e).normalized();

  // all partners on a line through the particle, in 3-D
  {
    std::vector<Vec3> d{-1.5 * e, -0.8 * e, 0.6 * e, 1.1 * e, 1.7 * e};
    std::vector<double> V(d.size(), 1.0);
    std::vector<Mat3> H(d.size());
    const double r = CSPH::corrected_hessian_weights(k3, R, ActiveDims(), int(d.size()), d.data(),
                                                     V.data(), H.data());
    EXPECT_LT(r, 1e-8) << "collinear 3-D";
    EXPECT_GE(r, 0.0);
  }
  // exactly on the x axis
  {
    std::vector<Vec3> d{Vec3(-1, 0, 0), Vec3(0.9, 0, 0), Vec3(1.4, 0, 0)};
    std::vector<double> V(d.size(), 1.0);
    std::vector<Mat3> H(d.size());
    const double r = CSPH::corrected_hessian_weights(k3, R, ActiveDims(), int(d.size()), d.data(),
                                                     V.data(), H.data());
    EXPECT_LT(r, 1e-8) << "axis-collinear 3-D";
    EXPECT_GE(r, 0.0);
  }
  // in a plane, in 3-D
  {
    std::vector<Vec3> d;
    for (int n = 0; n < 12; ++n) {
      const double phi = 0.5 + n * 0.523, rr = 0.5 + 0.1 * n;
      d.push_back(rr * (std::cos(phi) * e + std::sin(phi) * f));
    }
    std::vector<double> V(d.size(), 1.0);
    std::vector<Mat3> H(d.size());
    const double r = CSPH::corrected_hessian_weights(k3, R, ActiveDims(), int(d.size()), d.data(),
                                                     V.data(), H.data());
    EXPECT_LT(r, 1e-8) << "coplanar 3-D";
  }
  // on a line in 2-D
  {
    const Vec3 e2(0.6, 0.8, 0.0);
    std::vector<Vec3> d{-1.2 * e2, 0.7 * e2, 1.5 * e2};
    std::vector<double> V(d.size(), 1.0);
    std::vector<Mat3> H(d.size());
    const double r = CSPH::corrected_hessian_weights(k2, R, ActiveDims(true, true, false),
                                                     int(d.size()), d.data(), V.data(), H.data());
    EXPECT_LT(r, 1e-8) << "collinear 2-D";
  }
  // no partners at all
  {
    Mat3 H[1];
    EXPECT_EQ(CSPH::corrected_hessian_weights(k3, R, ActiveDims(), 0, nullptr, nullptr, H), 0.0);
  }
  // a generic 3-D cloud is well conditioned; the same points in 2-D (projected) too
  {
    std::vector<Vec3> d;
    for (int n = 0; n < 20; ++n) d.push_back(1.8 * random_vector(gen) / std::sqrt(3.0));
    std::vector<double> V(d.size(), 1.0);
    std::vector<Mat3> H(d.size());
    EXPECT_GT(CSPH::corrected_hessian_weights(k3, R, ActiveDims(), int(d.size()), d.data(),
                                              V.data(), H.data()),
              1e-3);
    const ActiveDims a2(true, true, false);
    for (Vec3 &v : d) v = a2.project(v);
    EXPECT_GT(
        CSPH::corrected_hessian_weights(k2, R, a2, int(d.size()), d.data(), V.data(), H.data()),
        1e-3);
  }
}

// ---------------------------------------------------------------------------------------------
// stabilised weights

TEST(StabilisedWeights, AreGradientPlusEtaHessianTimesH)
{
  std::mt19937 gen(3);
  for (int s = 0; s < 20; ++s) {
    const Vec3 g = random_vector(gen), h = random_vector(gen);
    Mat3 H = random_matrix(gen);
    H = (H + H.transpose()).eval();
    const double eta = 0.1 * s;
    const CSPH::StabilisedWeights sw = CSPH::stabilised_weights(g, H * h, h, eta);
    EXPECT_LT((sw.w - (g + eta * H * h)).norm(), 1e-14 * (1 + g.norm() + H.norm() * h.norm()));
    EXPECT_NEAR(sw.s, g.dot(h), 1e-15 * (1 + g.norm() * h.norm()));
  }
  const Vec3 g(0.3, -1.0, 2.0);
  const CSPH::StabilisedWeights zero =
      CSPH::stabilised_weights(g, Vec3(1, 1, 1), Vec3(1, 1, 1), 0.0);
  EXPECT_EQ(zero.w, g);
  // the components: w = g + eta H h with H = diag(1, 2, 3), h = (1, 0, -1), eta = 0.5
  const Mat3 D = Vec3(1.0, 2.0, 3.0).asDiagonal();
  const CSPH::StabilisedWeights sw =
      CSPH::stabilised_weights(g, D * Vec3(1, 0, -1), Vec3(1, 0, -1), 0.5);
  EXPECT_NEAR(sw.w[0], 0.3 + 0.5, 1e-15);
  EXPECT_NEAR(sw.w[1], -1.0, 1e-15);
  EXPECT_NEAR(sw.w[2], 2.0 - 1.5, 1e-15);
  EXPECT_NEAR(sw.s, 0.3 - 2.0, 1e-15);
}

TEST_P(HessianTest, StabilisedGradientOfLinearFieldIsExact)
{
  // f_j = sum_k (u_k - u_j) (x) w_jk - eta sum_l s_jl (f_l - f_j), f_l the standard corrected
  // gradient at partner l; for u = A x + b the Hessian part vanishes and f_l = f_j = A, so both
  // the one-hop sum and the full two-hop stabilised gradient are A (on the active directions)
  const Kernel k = kernel();
  const Cloud c = cloud();
  std::mt19937 gen(199 + dim());
  const Mat3 A = random_matrix(gen);
  const Vec3 b = random_vector(gen);
  const Mat3 P = active_identity(c.active);
  const Mat3 expected = A * P;
  const Vec3 h = h_vector();
  auto u = [&](int p) {
    return Vec3(A * c.active.project(c.x[p]) + b);
  };
  auto standard_gradient = [&](int l) {
    const GradientWeights g = gradient_at(k, c, l, SUPPORT);
    Mat3 f = Mat3::Zero();
    for (int n = 0; n < g.nb.size(); ++n) f += (u(g.nb.index[n]) - u(l)) * g.G[n].transpose();
    return f;
  };
  for (const Site &s : sites(dim())) {
    SCOPED_TRACE(s.name);
    const int j = c.index(s.i, s.j, s.k);
    const GradientWeights g = gradient_at(k, c, j, SUPPORT);
    const HessianWeights H = hessian_at(k, c, j, SUPPORT);
    ASSERT_EQ(g.nb.index, H.nb.index);
    ASSERT_GT(H.rcond, 0.0);
    const Mat3 fj = standard_gradient(j);
    EXPECT_LT((fj - expected).norm(), 1e-12 * (1.0 + A.norm()));

    Mat3 one_hop = Mat3::Zero(), one_hop_abs = Mat3::Zero(), two_hop = Mat3::Zero();
    Vec3 w_self = Vec3::Zero();
    double s_self = 0.0;
    // the Hessian part alone is exactly zero for linear u, and not negligible in size
    Mat3 hess_part = Mat3::Zero();
    double hess_scale = 0.0;
    for (int n = 0; n < g.nb.size(); ++n) {
      const int l = g.nb.index[n];
      const CSPH::StabilisedWeights sw = CSPH::stabilised_weights(g.G[n], H.H[n] * h, h, ETA);
      one_hop += (u(l) - u(j)) * sw.w.transpose();
      one_hop_abs += u(l) * sw.w.transpose();
      w_self -= sw.w;
      s_self -= sw.s;
      two_hop -= ETA * sw.s * (standard_gradient(l) - fj);
      hess_part += (u(l) - u(j)) * (ETA * H.H[n] * h).transpose();
      hess_scale += (u(l) - u(j)).norm() * ETA * (H.H[n] * h).norm();
    }
    one_hop_abs += u(j) * w_self.transpose();
    two_hop += one_hop;
    EXPECT_LT(hess_part.norm(), 1e-12 * hess_scale) << hess_part;
    EXPECT_GT(hess_scale, 1e-3 * A.norm());
    EXPECT_LT((one_hop - expected).norm(), 1e-11 * (1.0 + A.norm())) << one_hop << "\nvs\n"
                                                                     << expected;
    EXPECT_LT((one_hop_abs - expected).norm(), 1e-10 * (1.0 + A.norm() + b.norm()));
    EXPECT_LT((two_hop - expected).norm(), 1e-10 * (1.0 + A.norm())) << two_hop;
    // the s weights sum to zero with their self weight, and s_jl = g_jl . h
    double s_sum = s_self;
    for (int n = 0; n < g.nb.size(); ++n) s_sum += g.G[n].dot(h);
    EXPECT_NEAR(s_sum, 0.0, 1e-12);
  }
}

TEST(StabilisedGradient, ZigZagModeIsSeenOnlyByTheHessianTerm)
{
  // u_i = (-1)^i on a uniform 1-D lattice, R = 2 spacing: the standard corrected gradient is
  // blind to it at interior particles (zero-energy mode), the Hessian term is not:
  // eta sum_k (u_k - u_j) Hhat_jk h = -4 eta h (-1)^j V W''(spacing) = -4 eta (-1)^j / spacing for
  // the cubic spline and h = spacing (method.md 5.1)
  const double dx = 0.37, R = 2.0 * dx, eta = 0.3, h = dx;
  const ActiveDims a(true, false, false);
  const Cloud c = make_lattice(a, 12, dx);
  auto u = [](int p) {
    return (p % 2 == 0) ? 1.0 : -1.0;
  };
  for (KernelType t : {KernelType::CUBIC_SPLINE, KernelType::WENDLAND_C2}) {
    SCOPED_TRACE(type_name(t));
    const Kernel k(t, 1);
    const Vec3 hv(h, 0.0, 0.0);
    auto standard_gradient = [&](int l) {
      const GradientWeights g = gradient_at(k, c, l, R);
      double f = 0.0;
      for (int n = 0; n < g.nb.size(); ++n) f += (u(g.nb.index[n]) - u(l)) * g.G[n][0];
      return f;
    };
    for (int j = 4; j <= 7; ++j) {
      SCOPED_TRACE("j = " + std::to_string(j));
      const GradientWeights g = gradient_at(k, c, j, R);
      const HessianWeights H = hessian_at(k, c, j, R);
      const double standard = standard_gradient(j);
      EXPECT_LT(std::abs(standard), 1e-12 / dx);
      double hess_term = 0.0, stabilised = 0.0;
      for (int n = 0; n < g.nb.size(); ++n) {
        const int l = g.nb.index[n];
        const CSPH::StabilisedWeights sw = CSPH::stabilised_weights(g.G[n], H.H[n] * hv, hv, eta);
        hess_term += eta * (u(l) - u(j)) * (H.H[n] * hv)[0];
        stabilised += (u(l) - u(j)) * sw.w[0] - eta * sw.s * (standard_gradient(l) - standard);
      }
      const double expected = -4.0 * eta * h * u(j) * dx * k.deriv2(dx, R);
      EXPECT_NEAR(hess_term, expected, 1e-10 / dx);
      EXPECT_NEAR(stabilised, expected,
                  1e-10 / dx);    // the gradient-of-gradient term is blind too
      EXPECT_GT(std::abs(hess_term), 0.1 / dx);
      if (t == KernelType::CUBIC_SPLINE) {
        EXPECT_NEAR(hess_term, -4.0 * eta * u(j) / dx, 1e-10 / dx);
        EXPECT_GT(std::abs(hess_term), 1.0 / dx);
      }
    }
  }
}

TEST(KernelHessian, TimesVectorEqualsMatrixTimesVector)
{
  // the matrix-free product used by the stabilised weights is the kernel Hessian applied to h
  std::mt19937 gen(11);
  for (const KernelType type : {KernelType::CUBIC_SPLINE, KernelType::WENDLAND_C2})
    for (int dim = 1; dim <= 3; ++dim) {
      const Kernel k(type, dim);
      for (int s = 0; s < 50; ++s) {
        const Vec3 d = 0.6 * random_vector(gen), h = random_vector(gen);
        const Vec3 expected = CSPH::kernel_hessian(k, d, 1.3) * h;
        EXPECT_LT((CSPH::kernel_hessian_times(k, d, 1.3, h) - expected).norm(),
                  1e-12 * (1.0 + expected.norm()));
      }
      EXPECT_EQ(CSPH::kernel_hessian_times(k, Vec3::Zero(), 1.3, Vec3(1, 2, 3)), Vec3::Zero());
    }
}
