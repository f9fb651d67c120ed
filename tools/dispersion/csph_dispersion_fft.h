/* -*- c++ -*- ----------------------------------------------------------
   CSPH dispersion analysis: the symbols on an N^d grid of the Brillouin zone
   at once, by FFTs of the stencils (FFTW).
------------------------------------------------------------------------- */

#ifndef CSPH_DISPERSION_FFT_H
#define CSPH_DISPERSION_FFT_H

#include "csph_dispersion.h"

#include <fftw3.h>

namespace CSPH {
namespace Dispersion {

  // One point of the grid: reduced coordinates q/N in [0, 1)^d of the reciprocal basis, and k
  struct ZonePoint {
    Vec3 reduced;
    Vec3 k;
    Symbol symbol;
    bool blind;    // k != 0 where the plain corrected gradient vanishes: a mechanism of TL0
  };

  // k of reduced coordinates f: k . X_n = 2 pi f . n for the lattice sites X_n = n cell
  inline Vec3 wave_vector(const Lattice &lat, const Vec3 &reduced)
  {
    const Eigen::MatrixXd block = lat.cell.topLeftCorner(lat.dim, lat.dim);
    Vec3 k = Vec3::Zero();
    k.head(lat.dim) = 2.0 * M_PI * block.inverse() * reduced.head(lat.dim);
    return k;
  }

  // The transforms sum_n s(n) exp(2 pi i q.n/N) of `channels` real stencils s, for every q of the
  // grid, by one multi-dimensional FFT each (FFTW_BACKWARD has the + sign)
  class ZoneTransform {
   public:
    ZoneTransform(int dim, int n) : dim_(dim), n_(n), size_(1)
    {
      for (int d = 0; d < dim; d++) size_ *= n;
      data_ = fftw_alloc_complex(size_);
      int shape[3] = {n, n, n};
      plan_ = fftw_plan_dft(dim, shape, data_, data_, FFTW_BACKWARD, FFTW_ESTIMATE);
    }
    ~ZoneTransform()
    {
      fftw_destroy_plan(plan_);
      fftw_free(data_);
    }
    ZoneTransform(const ZoneTransform &) = delete;
    ZoneTransform &operator=(const ZoneTransform &) = delete;

    int size() const { return size_; }
    // flat index of integer coordinates, wrapped periodically
    int index(const std::array<int, 3> &cell) const
    {
      int flat = 0;
      for (int d = 0; d < dim_; d++) flat = flat * n_ + ((cell[d] % n_) + n_) % n_;
      return flat;
    }
    Vec3 reduced(int flat) const
    {
      Vec3 f = Vec3::Zero();
      for (int d = dim_ - 1; d >= 0; d--, flat /= n_) f[d] = double(flat % n_) / n_;
      return f;
    }
    // transform of the stencil values(site) placed at the sites' cells
    template <typename Value> std::vector<Complex> run(const Stencil &st, Value value)
    {
      for (int i = 0; i < size_; i++) data_[i][0] = data_[i][1] = 0.0;
      for (size_t m = 0; m < st.sites.size(); m++) data_[index(st.sites[m].cell)][0] += value(m);
      fftw_execute(plan_);
      std::vector<Complex> out(size_);
      for (int i = 0; i < size_; i++) out[i] = Complex(data_[i][0], data_[i][1]);
      return out;
    }

   private:
    int dim_, n_, size_;
    fftw_complex *data_;
    fftw_plan plan_;
  };

  // Every symbol on the N^d grid; N must exceed twice the stencil's reach so that no two sites
  // share a cell
  inline std::vector<ZonePoint> zone_symbols(const Stencil &st, const LatticeSetup &setup, int n)
  {
    const int dim = setup.lattice.dim;
    if (n <= 2 * st.reach)
      throw std::invalid_argument("zone grid " + std::to_string(n) + " must exceed " +
                                  std::to_string(2 * st.reach) + " (twice the stencil's reach)");
    ZoneTransform fft(dim, n);
    std::array<std::vector<Complex>, 3> gamma, hessian_h;
    for (int c = 0; c < 3; c++) {
      gamma[c] = fft.run(st, [&](size_t m) {
        return st.sites[m].gradient[c];
      });
      if (!st.hessian_h.empty())
        hessian_h[c] = fft.run(st, [&](size_t m) {
          return st.hessian_h[m][c];
        });
    }
    const std::vector<Complex> weight = fft.run(st, [&](size_t m) {
      return st.sites[m].weight;
    });
    double weight_sum = 0.0;
    for (const StencilSite &site : st.sites) weight_sum += site.weight;

    std::vector<ZonePoint> zone(fft.size());
    for (int i = 0; i < fft.size(); i++) {
      ZonePoint &point = zone[i];
      point.reduced = fft.reduced(i);
      point.k = wave_vector(setup.lattice, point.reduced);
      CVec3 plain(gamma[0][i], gamma[1][i], gamma[2][i]);
      point.symbol.nonaffine = nonaffine_symbol(weight[i].real(), weight_sum, plain, st.moment);
      point.symbol.gamma = plain;
      point.blind = i > 0 && plain.norm() < 1.0e-10 * st.moment.norm();
      if (setup.eta > 0.0) {
        const CVec3 hh(hessian_h[0][i], hessian_h[1][i], hessian_h[2][i]);
        point.symbol.gamma = stabilised_symbol(plain, hh, st.h, setup.eta);
      }
    }
    return zone;
  }

}    // namespace Dispersion
}    // namespace CSPH

#endif
