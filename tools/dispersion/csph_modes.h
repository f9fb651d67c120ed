/* -*- c++ -*- ----------------------------------------------------------
   CSPH modal analysis of a finite body: the stiffness matrix of the
   linearised total Lagrangian operator (hourglass energy included) about the
   reference state, and its frequencies. LAMMPS-independent.
------------------------------------------------------------------------- */

// The periodic analysis (csph_dispersion.h) sees no surface. A body's free and held surfaces
// have one-sided stencils, whose weights are larger than the interior's, and they can set the
// largest frequency, and so the stable time step (the 1-D bar's free end does). The same
// energy, E = sum_j V_j psi(F_j) + sum_j c_j / 2 sum_k w_jk |x_jk - F_j X_jk|^2, here has its
// exact second variation assembled particle by particle, with each particle's own weights:
//   dF_j = sum_s u_s (x) G_js, G_jk = g_jk, G_jj = -sum_k g_jk,
//   r_jk = u_k - u_j - dF_j X_jk = sum_s u_s C_jks, C_jks = [s = k] - [s = j] - G_js . X_jk.

#ifndef CSPH_MODES_H
#define CSPH_MODES_H

#include "csph_dispersion.h"

#include <Eigen/SparseCholesky>

namespace CSPH {
namespace Dispersion {

  struct Body {
    std::vector<Vec3> position;
    std::vector<double> volume;
    std::vector<bool> held;
    double support = 0.0;
    double density = 1.0;
    double hourglass = 0.25;
    Material material;
    int dim = 3;
    KernelType kernel = KernelType::CUBIC_SPLINE;
  };

  struct ParticleStencil {
    std::vector<int> node;         // the partners, then the particle itself
    std::vector<Vec3> gradient;    // G_js, per node
    std::vector<double> weight;    // w_jk, per partner
    double coefficient = 0.0;      // c_j
  };

  // every particle within the support (brute force: the bodies analysed here are small)
  inline ParticleStencil particle_stencil(const Body &body, int j)
  {
    ParticleStencil st;
    std::vector<Vec3> offsets;
    std::vector<double> distances, volumes;
    for (int k = 0; k < int(body.position.size()); k++) {
      const Vec3 d = body.position[k] - body.position[j];
      if (k == j || d.norm() >= body.support) continue;
      st.node.push_back(k);
      offsets.push_back(d);
      distances.push_back(d.norm());
      volumes.push_back(body.volume[k]);
    }
    const int n = int(offsets.size());
    st.gradient.resize(n);
    st.weight.resize(n);
    const ActiveDims active(true, body.dim > 1, body.dim > 2);
    const GradientFit fit = least_squares_gradient(
        Kernel(body.kernel, body.dim), body.support, active, n, distances.data(), offsets.data(),
        volumes.data(), st.gradient.data(), st.weight.data());
    if (fit.rcond <= 0.0) throw std::runtime_error("particle with a singular moment matrix");
    st.coefficient = hourglass_coefficient(body.hourglass * body.material.hourglass_modulus(),
                                           body.volume[j], fit.moment, body.dim);
    st.node.push_back(j);
    st.gradient.push_back(self_weight(n, st.gradient.data()));
    return st;
  }

  // the second variation of E, entry by entry: add(row, column, value) with rows and columns
  // dim * particle + direction
  template <class Add> void assemble_stiffness(const Body &body, Add add)
  {
    const int n = int(body.position.size()), dim = body.dim;
    const Tangent A = material_tangent(body.material, Mat3::Identity(), dim);
    for (int j = 0; j < n; j++) {
      const ParticleStencil st = particle_stencil(body, j);
      const int nodes = int(st.node.size()), partners = nodes - 1;
      for (int s = 0; s < nodes; s++)
        for (int t = 0; t < nodes; t++)
          for (int a = 0; a < dim; a++)
            for (int c = 0; c < dim; c++) {
              double sum = 0.0;
              for (int b = 0; b < dim; b++)
                for (int d = 0; d < dim; d++)
                  sum += A[27 * a + 9 * b + 3 * c + d] * st.gradient[s][b] * st.gradient[t][d];
              add(dim * st.node[s] + a, dim * st.node[t] + c, body.volume[j] * sum);
            }
      if (st.coefficient == 0.0) continue;
      for (int k = 0; k < partners; k++) {
        const Vec3 X = body.position[st.node[k]] - body.position[j];
        std::vector<double> C(nodes);
        for (int s = 0; s < nodes; s++) C[s] = (s == k) - (s == partners) - st.gradient[s].dot(X);
        const double scale = st.coefficient * st.weight[k];
        for (int s = 0; s < nodes; s++)
          for (int t = 0; t < nodes; t++)
            for (int a = 0; a < dim; a++)
              add(dim * st.node[s] + a, dim * st.node[t] + a, scale * C[s] * C[t]);
      }
    }
  }

  // K, dense
  inline Eigen::MatrixXd body_stiffness(const Body &body)
  {
    const int size = body.dim * int(body.position.size());
    Eigen::MatrixXd K = Eigen::MatrixXd::Zero(size, size);
    assemble_stiffness(body, [&](int r, int c, double v) {
      K(r, c) += v;
    });
    return K;
  }

  // the free directions (not held) and their 1 / sqrt(mass)
  struct FreeDirections {
    std::vector<int> index;    // free number of each direction, -1: held
    std::vector<double> inverse_root_mass;
  };

  inline FreeDirections free_directions(const Body &body)
  {
    FreeDirections free;
    for (int i = 0; i < int(body.position.size()); i++)
      for (int a = 0; a < body.dim; a++) {
        free.index.push_back(body.held[i] ? -1 : int(free.inverse_root_mass.size()));
        if (!body.held[i])
          free.inverse_root_mass.push_back(1.0 / std::sqrt(body.density * body.volume[i]));
      }
    return free;
  }

  inline double signed_root(double square)
  {
    return square >= 0.0 ? std::sqrt(square) : -std::sqrt(-square);
  }

  // the angular frequencies of the free directions, ascending (negative: an unstable mode);
  // dense, for bodies of a few thousand directions
  inline std::vector<double> body_frequencies(const Body &body)
  {
    const FreeDirections free = free_directions(body);
    const int m = int(free.inverse_root_mass.size());
    Eigen::MatrixXd scaled = Eigen::MatrixXd::Zero(m, m);
    assemble_stiffness(body, [&](int r, int c, double v) {
      const int fr = free.index[r], fc = free.index[c];
      if (fr >= 0 && fc >= 0)
        scaled(fr, fc) += free.inverse_root_mass[fr] * v * free.inverse_root_mass[fc];
    });
    const Eigen::SelfAdjointEigenSolver<Eigen::MatrixXd> solver(scaled, Eigen::EigenvaluesOnly);
    std::vector<double> omega(m);
    for (int i = 0; i < m; i++) omega[i] = signed_root(solver.eigenvalues()[i]);
    return omega;
  }

  // the lowest angular frequency, by inverse iteration on the sparse K (large bodies)
  inline double lowest_frequency(const Body &body)
  {
    const FreeDirections free = free_directions(body);
    const int m = int(free.inverse_root_mass.size());
    std::vector<Eigen::Triplet<double>> entries;
    assemble_stiffness(body, [&](int r, int c, double v) {
      const int fr = free.index[r], fc = free.index[c];
      if (fr >= 0 && fc >= 0)
        entries.emplace_back(fr, fc, free.inverse_root_mass[fr] * v * free.inverse_root_mass[fc]);
    });
    Eigen::SparseMatrix<double> scaled(m, m);
    scaled.setFromTriplets(entries.begin(), entries.end());
    const Eigen::SimplicialLDLT<Eigen::SparseMatrix<double>> factor(scaled);
    if (factor.info() != Eigen::Success)
      throw std::runtime_error("the stiffness of the free directions is not positive definite");
    Eigen::VectorXd x = Eigen::VectorXd::Ones(m);
    double rayleigh = 0.0;
    for (int it = 0; it < 200; it++) {
      x = factor.solve(x).normalized();
      const double next = x.dot(scaled * x);
      if (std::abs(next - rayleigh) <= 1e-14 * next) break;
      rayleigh = next;
    }
    return std::sqrt(rayleigh);
  }

}    // namespace Dispersion
}    // namespace CSPH

#endif
