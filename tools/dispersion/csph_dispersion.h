/* -*- c++ -*- ----------------------------------------------------------
   CSPH dispersion analysis: the symbol of the linearised CSPH operators on a
   periodic lattice, from the package's numerics headers and FFTW.
   LAMMPS-independent; see doc/src/Howto_csph_dispersion.rst.
------------------------------------------------------------------------- */

// On a Bravais lattice every particle has the same stencil, so the stiffness of the linearised
// operator is block-circulant and diagonal in plane waves u_j = a exp(i k.X_j). Every CSPH form
// here is the variation of E = sum_j V psi(F_j) + E_hourglass, with F_j = sum_m u_{j+m} (x) G(m)
// for a weight stencil G (the corrected gradient weights g, with self weight -sum g, or the
// paper's stabilised weights g^s). With gamma(k) = sum_m G(m) exp(i k.X_m) the stiffness is
//   K(k)_ac = V A_abcd conj(gamma_b) gamma_d + c S(k) delta_ac,
// A the material tangent dP/dF at the state linearised about, c the hourglass coefficient and
// S(k) = sum_m w(m) |exp(i k.X_m) - 1|^2 - conj(gamma) M gamma the non-affine part of the
// plane wave's offsets (csph_hourglass.h). The paper's weights are a two-hop convolution, so
// their symbol is a product: gamma_s = gamma + eta (Hh(k) - gamma (gamma . h)), Hh the symbol
// of the corrected Hessian weights applied to h (csph_hessian.h). FFTs of the stencils G, w and
// Hh over an N^d grid of the Brillouin zone give every symbol on the grid at once; the direct
// sums give them at any k.

#ifndef CSPH_DISPERSION_H
#define CSPH_DISPERSION_H

#include "csph_correction.h"
#include "csph_hessian.h"
#include "csph_hourglass.h"
#include "csph_kernel.h"
#include "csph_linalg.h"
#include "csph_material.h"
#include "csph_plasticity.h"

#include <array>
#include <complex>
#include <functional>
#include <stdexcept>
#include <string>
#include <vector>

namespace CSPH {
namespace Dispersion {

  using Complex = std::complex<double>;
  using CVec3 = Eigen::Vector3cd;
  using CMat3 = Eigen::Matrix3cd;
  using Tangent = std::array<double, 81>;    // A_abcd at index 27 a + 9 b + 3 c + d

  struct Lattice {
    std::string name;
    int dim;
    Mat3 cell;    // rows: primitive vectors, nearest-neighbour distance 1; unused rows zero
  };

  inline Lattice lattice_by_name(const std::string &name)
  {
    const double s3 = std::sqrt(3.0), s2 = std::sqrt(2.0);
    Mat3 cell = Mat3::Zero();
    if (name == "line") {
      cell(0, 0) = 1.0;
      return {name, 1, cell};
    }
    if (name == "square" || name == "hexagonal") {
      cell << 1.0, 0.0, 0.0, 0.0, 1.0, 0.0, 0.0, 0.0, 0.0;
      if (name == "hexagonal") cell.row(1) << 0.5, 0.5 * s3, 0.0;
      return {name, 2, cell};
    }
    if (name == "cubic") return {name, 3, Mat3::Identity()};
    if (name == "fcc") {
      cell << 0.0, 1.0, 1.0, 1.0, 0.0, 1.0, 1.0, 1.0, 0.0;
      return {name, 3, cell / s2};
    }
    throw std::invalid_argument("unknown lattice '" + name +
                                "' (allowed: line, square, hexagonal, cubic, fcc)");
  }

  // What is linearised: the lattice, kernel and support (in nearest-neighbour spacings), the
  // material at density 1, the homogeneous deformation F0 of the state, and the stabilisation.
  struct LatticeSetup {
    Lattice lattice = lattice_by_name("cubic");
    KernelType kernel = KernelType::CUBIC_SPLINE;
    double support = 2.0;
    Material material;
    Mat3 F0 = Mat3::Identity();
    double hourglass = 0.25;    // alpha of csph_hourglass.h
    double eta = 0.0;           // the paper's stabilisation, h = hscale support/2 (1, 1, 1)
    double hscale = 1.0;

    ActiveDims active() const { return ActiveDims(true, lattice.dim > 1, lattice.dim > 2); }
  };

  struct StencilSite {
    std::array<int, 3> cell;    // integer lattice coordinates
    Vec3 offset;                // X_m
    Vec3 gradient;              // G(m): corrected gradient, or stabilised, weight
    double weight;              // w(m), the hourglass energy's scalar weight
  };

  // The stencil of one particle, the self site (m = 0, weights minus the sums) included.
  struct Stencil {
    std::vector<StencilSite> sites;
    Mat3 moment = Mat3::Zero();    // sum_m w(m) X_m X_m^T
    double volume = 0.0;
    double hourglass_coefficient = 0.0;
    Vec3 h = Vec3::Zero();          // the paper's stabilisation vector
    std::vector<Vec3> hessian_h;    // Hhat(m) h, per site (eta forms only)
    int reach = 0;                  // largest |integer coordinate| of a site
  };

  inline Stencil build_stencil(const LatticeSetup &setup)
  {
    const Lattice &lat = setup.lattice;
    const ActiveDims active = setup.active();
    Stencil st;
    st.volume = std::abs(Eigen::MatrixXd(lat.cell.topLeftCorner(lat.dim, lat.dim)).determinant());
    const int span = int(std::ceil(setup.support * 2.0)) + 1;
    std::vector<Vec3> offsets;
    for (int i = -span; i <= span; i++)
      for (int j = (lat.dim > 1 ? -span : 0); j <= (lat.dim > 1 ? span : 0); j++)
        for (int k = (lat.dim > 2 ? -span : 0); k <= (lat.dim > 2 ? span : 0); k++) {
          const Vec3 X = lat.cell.transpose() * Vec3(i, j, k);
          const double r = X.norm();
          if (r <= 0.0 || r >= setup.support) continue;
          st.sites.push_back({{i, j, k}, X, Vec3::Zero(), 0.0});
          offsets.push_back(X);
          st.reach = std::max({st.reach, std::abs(i), std::abs(j), std::abs(k)});
        }
    const int n = int(offsets.size());
    std::vector<double> distances(n), volumes(n, st.volume), scalar(n);
    std::vector<Vec3> gradients(n);
    for (int m = 0; m < n; m++) distances[m] = offsets[m].norm();
    const Kernel kernel(setup.kernel, lat.dim);
    const GradientFit fit =
        least_squares_gradient(kernel, setup.support, active, n, distances.data(), offsets.data(),
                               volumes.data(), gradients.data(), scalar.data());
    if (fit.rcond <= 0.0) throw std::runtime_error("singular moment matrix on this lattice");
    st.moment = fit.moment;
    const Material &law = setup.material;
    st.hourglass_coefficient = hourglass_coefficient(setup.hourglass * law.hourglass_modulus(),
                                                     st.volume, st.moment, lat.dim);
    for (int m = 0; m < n; m++) {
      st.sites[m].gradient = gradients[m];
      st.sites[m].weight = scalar[m];
    }
    st.sites.push_back({{0, 0, 0}, Vec3::Zero(), self_weight(n, gradients.data()), 0.0});
    for (int m = 0; m < n; m++) st.sites.back().weight -= scalar[m];
    if (setup.eta > 0.0) {
      st.h = active.project(Vec3::Ones()) * (0.5 * setup.hscale * setup.support);
      st.hessian_h.resize(n);
      corrected_hessian_times(kernel, setup.support, active, n, offsets.data(), volumes.data(),
                              st.h, st.hessian_h.data());
      st.hessian_h.push_back(Vec3::Zero());
      for (int m = 0; m < n; m++) st.hessian_h.back() -= st.hessian_h[m];
    }
    return st;
  }

  // A_abcd = dP_ab / dF_cd at F0 of a first Piola stress P(F), by central differences,
  // restricted to the active directions (plane strain in 2-D)
  inline Tangent tangent_of(const std::function<Mat3(const Mat3 &)> &first_piola, const Mat3 &F0,
                            int dim)
  {
    Tangent A{};
    const double step = 1.0e-6;
    for (int c = 0; c < dim; c++)
      for (int d = 0; d < dim; d++) {
        Mat3 plus = F0, minus = F0;
        plus(c, d) += step;
        minus(c, d) -= step;
        const Mat3 dP = (first_piola(plus) - first_piola(minus)) / (2.0 * step);
        for (int a = 0; a < dim; a++)
          for (int b = 0; b < dim; b++) A[27 * a + 9 * b + 3 * c + d] = dP(a, b);
      }
    return A;
  }

  // the material's tangent at F0
  inline Tangent material_tangent(const Material &law, const Mat3 &F0, int dim)
  {
    return tangent_of(
        [&](const Mat3 &F) {
          return Mat3(law.first_piola(F));
        },
        F0, dim);
  }

  // The isochoric plastic flow of a compression S along the first axis: diag(S, S^-1/2,
  // S^-1/2), in plane strain diag(S, 1/S)
  inline Mat3 isochoric_compression(double S, int dim)
  {
    Mat3 F = Mat3::Identity();
    F(0, 0) = S;
    for (int d = 1; d < dim; d++) F(d, d) = std::pow(S, -1.0 / (dim - 1));
    return F;
  }

  // The tangent of a J2 solid with the elastic moduli of `law` (Hencky elasticity) that has
  // flowed plastically to F0, its elastic strain zero (Cp = F0^T F0): the elastic, unloading,
  // response, the stiffest that the flowed state has. Its stiffness in the reference weights
  // grows as F0 compresses the stencil: A ~ F0^-1 C F0^-T.
  inline Tangent flowed_tangent(const Material &law, const Mat3 &F0, int dim)
  {
    const J2Plasticity elastic{law.kappa, law.mu, HUGE_VAL, 0.0};
    PlasticState flowed;
    flowed.cp_inverse = (F0.transpose() * F0).inverse();
    return tangent_of(
        [&](const Mat3 &F) {
          return J2Plasticity::first_piola(elastic.return_map(F, flowed), F);
        },
        F0, dim);
  }

  // The symbols of one wave vector: gamma (of G, stabilised for eta > 0) and S
  struct Symbol {
    CVec3 gamma = CVec3::Zero();
    double nonaffine = 0.0;
  };

  // gamma_s from the symbols of the plain gradient and of the Hessian weights applied to h
  inline CVec3 stabilised_symbol(const CVec3 &gamma, const CVec3 &hessian_h, const Vec3 &h,
                                 double eta)
  {
    const Complex along_h = gamma.cwiseProduct(h.cast<Complex>()).sum();    // gamma . h
    return gamma + eta * (hessian_h - gamma * along_h);
  }

  // S(k) from the transform of w at k and sum_m w(m) (both real, w being even)
  inline double nonaffine_symbol(double weight_transform, double weight_sum, const CVec3 &gamma,
                                 const Mat3 &moment)
  {
    const double phases = 2.0 * (weight_sum - weight_transform);
    // gamma^H M gamma, with the plain (unstabilised) gradient symbol
    const double fitted = (gamma.adjoint() * moment.cast<Complex>() * gamma)(0, 0).real();
    return phases - fitted;
  }

  // The symbols at any wave vector k, by direct sums over the stencil
  inline Symbol direct_symbol(const Stencil &st, const LatticeSetup &setup, const Vec3 &k)
  {
    CVec3 gamma = CVec3::Zero(), hessian_h = CVec3::Zero();
    double transform = 0.0, weight_sum = 0.0;
    for (size_t m = 0; m < st.sites.size(); m++) {
      const Complex phase = std::exp(Complex(0.0, k.dot(st.sites[m].offset)));
      gamma += phase * st.sites[m].gradient.cast<Complex>();
      if (!st.hessian_h.empty()) hessian_h += phase * st.hessian_h[m].cast<Complex>();
      transform += st.sites[m].weight * phase.real();
      weight_sum += st.sites[m].weight;
    }
    Symbol symbol;
    symbol.nonaffine = nonaffine_symbol(transform, weight_sum, gamma, st.moment);
    symbol.gamma = setup.eta > 0.0 ? stabilised_symbol(gamma, hessian_h, st.h, setup.eta) : gamma;
    return symbol;
  }

  // the material part V A(conj gamma, gamma) of K(k), on the active block
  inline CMat3 material_stiffness(const CVec3 &gamma, double volume, const Tangent &A, int dim)
  {
    CMat3 K = CMat3::Zero();
    for (int a = 0; a < dim; a++)
      for (int c = 0; c < dim; c++) {
        Complex sum = 0.0;
        for (int b = 0; b < dim; b++)
          for (int d = 0; d < dim; d++)
            sum += A[27 * a + 9 * b + 3 * c + d] * std::conj(gamma[b]) * gamma[d];
        K(a, c) = volume * sum;
      }
    return K;
  }

  // K(k): the material part plus c S delta
  inline CMat3 stiffness(const Symbol &symbol, const Stencil &st, const Tangent &A, int dim)
  {
    CMat3 K = material_stiffness(symbol.gamma, st.volume, A, dim);
    for (int a = 0; a < dim; a++) K(a, a) += st.hourglass_coefficient * symbol.nonaffine;
    return K;
  }

  // The continuum's K for the same tangent: gamma = i k, no hourglass energy
  inline CMat3 continuum_stiffness(const Vec3 &k, const Stencil &st, const Tangent &A, int dim)
  {
    return material_stiffness(Complex(0.0, 1.0) * k.cast<Complex>(), st.volume, A, dim);
  }

  // frequencies, ascending, of mass rho V = V (density 1); negative for an unstable branch
  inline std::vector<double> frequencies(const CMat3 &K, double volume, int dim)
  {
    const Eigen::MatrixXcd block = K.topLeftCorner(dim, dim);
    const Eigen::SelfAdjointEigenSolver<Eigen::MatrixXcd> solver(block, Eigen::EigenvaluesOnly);
    std::vector<double> omega(dim);
    for (int b = 0; b < dim; b++) {
      const double square = solver.eigenvalues()[b] / volume;
      omega[b] = square >= 0.0 ? std::sqrt(square) : -std::sqrt(-square);
    }
    return omega;
  }

}    // namespace Dispersion
}    // namespace CSPH

#endif
