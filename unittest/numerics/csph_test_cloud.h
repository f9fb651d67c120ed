// Shared helpers of the numerics tests: perturbed particle clouds on lattice blocks in 1-D,
// 2-D and 3-D, their neighbourhoods and the test sites (interior, face, corner).

#ifndef CSPH_TEST_CLOUD_H
#define CSPH_TEST_CLOUD_H

#include "csph_correction.h"

#include <Eigen/Geometry>

#include <cmath>
#include <random>
#include <string>
#include <vector>

namespace CSPHTestCloud {

using CSPH::ActiveDims;
using CSPH::KernelType;
using CSPH::Mat3;
using CSPH::Vec3;

inline std::string type_name(KernelType t)
{
  return t == KernelType::CUBIC_SPLINE ? "CubicSpline" : "WendlandC2";
}

inline ActiveDims active_for(int dim)
{
  return ActiveDims(true, dim >= 2, dim >= 3);
}

inline Mat3 active_identity(const ActiveDims &a)
{
  return Mat3::Identity() - a.held_identity();
}

// A block of n^d particles (n along each active direction, one layer along held ones) with
// spacing dx, each position perturbed uniformly by up to +-perturb*dx in every active direction,
// and volumes dx^d times a random factor in [0.8, 1.2] (the identities hold for any volumes).
struct Cloud {
  ActiveDims active;
  int n = 0;
  double dx = 1.0;
  std::vector<Vec3> x;
  std::vector<double> volume;

  int index(int i, int j, int k) const
  {
    const int ny = active[1] ? n : 1;
    const int nz = active[2] ? n : 1;
    return (i * ny + j) * nz + k;
  }
};

inline Cloud make_cloud(const ActiveDims &active, int n, double dx, double perturb, unsigned seed,
                 const Vec3 &origin = Vec3(1.5, -2.0, 0.7))
{
  Cloud c;
  c.active = active;
  c.n = n;
  c.dx = dx;
  std::mt19937 gen(seed);
  std::uniform_real_distribution<double> shift(-perturb * dx, perturb * dx);
  std::uniform_real_distribution<double> vfac(0.8, 1.2);
  const int nx = n, ny = active[1] ? n : 1, nz = active[2] ? n : 1;
  const double cell = std::pow(dx, active.count());
  for (int i = 0; i < nx; ++i)
    for (int j = 0; j < ny; ++j)
      for (int k = 0; k < nz; ++k) {
        Vec3 p = origin + dx * Vec3(i, j, k);
        for (int d = 0; d < 3; ++d)
          if (active[d]) p[d] += shift(gen);
        c.x.push_back(p);
        c.volume.push_back(cell * vfac(gen));
      }
  return c;
}

// partners k != j within the support, offsets x_k - x_j projected onto the active directions
struct Neighbourhood {
  std::vector<int> index;
  std::vector<Vec3> offset;
  std::vector<double> volume;
  int size() const { return int(index.size()); }
};

inline Neighbourhood partners(const Cloud &c, int j, double support)
{
  Neighbourhood nb;
  for (int k = 0; k < int(c.x.size()); ++k) {
    if (k == j) continue;
    const Vec3 d = c.active.project(c.x[k] - c.x[j]);
    if (d.norm() >= support) continue;
    nb.index.push_back(k);
    nb.offset.push_back(d);
    nb.volume.push_back(c.volume[k]);
  }
  return nb;
}

struct Site {
  const char *name;
  int i, j, k;
};

// interior (full support inside the 6^d block with support 2 dx), on a face, at a corner
inline std::vector<Site> sites(int dim)
{
  const int m = 3;
  const int y = dim >= 2 ? m : 0, z = dim >= 3 ? m : 0;
  std::vector<Site> s{{"interior", m, y, z}, {"corner", 0, 0, 0}};
  if (dim == 1)
    s.push_back({"next-to-end", 1, 0, 0});
  else
    s.push_back({"face", 0, y, z});
  return s;
}

inline Mat3 random_matrix(std::mt19937 &gen)
{
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  Mat3 A;
  for (int a = 0; a < 3; ++a)
    for (int b = 0; b < 3; ++b) A(a, b) = u(gen);
  return A;
}

inline Vec3 random_vector(std::mt19937 &gen)
{
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  return Vec3(u(gen), u(gen), u(gen));
}

inline Mat3 random_rotation(std::mt19937 &gen)
{
  std::normal_distribution<double> n(0.0, 1.0);
  Eigen::Quaterniond q(n(gen), n(gen), n(gen), n(gen));
  return q.normalized().toRotationMatrix();
}

}    // namespace CSPHTestCloud

#endif
