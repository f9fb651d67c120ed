/* -*- c++ -*- ----------------------------------------------------------
   CSPH package for LAMMPS: corrected smoothed particle hydrodynamics for solids.
   This file is LAMMPS-independent numerics; see src/CSPH/README.
------------------------------------------------------------------------- */

#ifndef CSPH_CELL_LIST_H
#define CSPH_CELL_LIST_H

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdint>
#include <utility>
#include <vector>

namespace CSPH {

// Spatial bins over reference positions, for finding partners in the reference configuration
// whatever the current one is. Periodic directions wrap the bin index over [lo, hi); others
// span the points. Queries return every point in the bins around a position, a superset of
// the points within bin_size (callers filter by distance and remove duplicate images).
class CellList {
 public:
  CellList(const std::vector<std::array<double, 3>> &points, double bin_size,
           const bool periodic[3], const double lo[3], const double hi[3])
  {
    for (int d = 0; d < 3; d++) {
      wrap[d] = periodic[d];
      origin[d] = lo[d];
      double top = hi[d];
      if (!wrap[d]) {
        origin[d] = top = points.empty() ? 0.0 : points[0][d];
        for (const auto &p : points) {
          origin[d] = std::min(origin[d], p[d]);
          top = std::max(top, p[d]);
        }
      }
      // periodic bins tile the period exactly and are at least bin_size wide
      if (wrap[d]) {
        count[d] = std::max<int64_t>(1, int64_t(std::floor((top - origin[d]) / bin_size)));
        width[d] = (top - origin[d]) / count[d];
      } else {
        count[d] = int64_t(std::floor((top - origin[d]) / bin_size)) + 1;
        width[d] = bin_size;
      }
    }
    entries.reserve(points.size());
    for (size_t i = 0; i < points.size(); i++) entries.emplace_back(key_of(points[i]), int(i));
    std::sort(entries.begin(), entries.end());
  }

  // indices of all points in the 3x3x3 bins around position p
  void near(const std::array<double, 3> &p, std::vector<int> &found) const
  {
    found.clear();
    int64_t home[3];
    for (int d = 0; d < 3; d++) home[d] = bin(p[d], d);
    for (int64_t a = -1; a <= 1; a++)
      for (int64_t b = -1; b <= 1; b++)
        for (int64_t c = -1; c <= 1; c++) {
          const int64_t cell[3] = {home[0] + a, home[1] + b, home[2] + c};
          int64_t key = 0;
          bool inside = true;
          for (int d = 0; d < 3; d++) {
            int64_t index = cell[d];
            if (wrap[d]) index = ((index % count[d]) + count[d]) % count[d];
            if (index < 0 || index >= count[d]) inside = false;
            key = key * count[d] + index;
          }
          if (inside) append_bin(key, found);
        }
    std::sort(found.begin(), found.end());
    found.erase(std::unique(found.begin(), found.end()), found.end());
  }

 private:
  bool wrap[3];
  double width[3];
  double origin[3];
  int64_t count[3];
  std::vector<std::pair<int64_t, int>> entries;    // (bin key, point index), sorted

  int64_t bin(double coordinate, int d) const
  {
    int64_t index = int64_t(std::floor((coordinate - origin[d]) / width[d]));
    if (wrap[d]) return ((index % count[d]) + count[d]) % count[d];
    return std::min(std::max<int64_t>(index, 0), count[d] - 1);
  }

  int64_t key_of(const std::array<double, 3> &p) const
  {
    return (bin(p[0], 0) * count[1] + bin(p[1], 1)) * count[2] + bin(p[2], 2);
  }

  void append_bin(int64_t key, std::vector<int> &found) const
  {
    auto it = std::lower_bound(entries.begin(), entries.end(), std::make_pair(key, -1));
    for (; it != entries.end() && it->first == key; ++it) found.push_back(it->second);
  }
};

}    // namespace CSPH

#endif
