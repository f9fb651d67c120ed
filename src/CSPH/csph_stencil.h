/* -*- c++ -*- ----------------------------------------------------------
   LAMMPS - Large-scale Atomic/Molecular Massively Parallel Simulator
   https://www.lammps.org/, Sandia National Laboratories
   LAMMPS development team: developers@lammps.org

   Copyright (2003) Sandia Corporation.  Under the terms of Contract
   DE-AC04-94AL85000 with Sandia Corporation, the U.S. Government retains
   certain rights in this software.  This software is distributed under
   the GNU General Public License.

   See the README file in the top-level LAMMPS directory.
------------------------------------------------------------------------- */

#ifndef LMP_CSPH_STENCIL_H
#define LMP_CSPH_STENCIL_H

#include "pointers.h"

#include "csph_correction.h"
#include "csph_plasticity.h"

#include <array>
#include <memory>
#include <string>
#include <vector>

namespace CSPH {
class CellList;
}

namespace LAMMPS_NS {

// everything the weights of one particle were built from
class CSPHBuiltRow {
 public:
  int n;
  const int *index;                 // local indices of the partners
  const CSPH::Vec3 *fit_offsets;    // projected onto the active directions
  const double *distances;          // kernel distances
  const double *volumes;
  const CSPH::Vec3 *gradients;
  double support;
  const std::string *command;    // the build's command, for error messages
};

// Where each quantity lives in a partner's row of weights and in a particle's block of values
// of the partner store. Every reader and writer of the store goes through this layout.
struct CSPHLayout {
  bool hourglass = false;    // per partner c w_k, per particle c M (csph_hourglass.h)
  bool eta = false;          // per partner the paper's stabilised weights w_k (3) and s_k (1)
  bool history = false;      // per particle F_r (incremental gradient, F = f F_r)
  // per particle the inverse metric of its last rebuild and the deformation gradient of the
  // last force evaluation (direct form: they migrate and restart with the particle)
  bool metric = false;
  bool plastic = false;    // per particle the J2 state (csph_plasticity.h), when a type is plastic

  int per_partner() const { return 3 + int(hourglass) + 4 * int(eta); }
  int per_atom() const
  {
    return 9 * (int(hourglass) + int(history) + 2 * int(metric)) +
        CSPH::PLASTIC_VALUES * int(plastic);
  }
  static constexpr int GRADIENT = 0;
  int hourglass_weight() const { return 3; }
  int eta_weights() const { return 3 + int(hourglass); }
  static constexpr int SCALED_MOMENT = 0;
  int history_values() const { return 9 * int(hourglass); }
  int metric_values() const { return 9 * (int(hourglass) + int(history)); }
  int last_gradient_values() const { return metric_values() + 9; }
  int plastic_values() const { return 9 * (int(hourglass) + int(history) + 2 * int(metric)); }
};

// The partners of one owned atom: local indices (closest image) and their weights
struct CSPHStencilRow {
  int n;
  const int *index;
  const double *weights;    // planes of `capacity` values, one per weight, see CSPHLayout
  int capacity;
  // weight `at` of every partner, contiguous
  const double *plane(int at) const { return weights + at * capacity; }
  double weight(int k, int at) const { return weights[at * capacity + k]; }
};

// What a pair style tells the stencil about its particles
class CSPHStencilClient {
 public:
  virtual ~CSPHStencilClient() = default;
  virtual bool member(int i) const = 0;                   // atom i is part of the body
  virtual double support(int j) const = 0;                // support radius of owned atom j
  virtual double hourglass_stiffness(int j) const = 0;    // alpha times its modulus
  // the paper's stabilised weights of owned atom j (CSPHLayout::eta) into its row (planes of
  // the store's capacity)
  virtual void eta_weights(int, const CSPHBuiltRow &, double *) const {}
};

// The partners of each owned particle and their weights: the partner search, the weights of
// the corrected gradient (and of the stabilisations) and the map from partner IDs to local
// indices. The data lives in the internal fix CSPH/PARTNERS, which migrates and restarts it.
class CSPHStencil : protected Pointers {
 public:
  // the partners of owned atom j: local indices (closest image) and weights
  using Row = CSPHStencilRow;

  // the configuration in which a build finds partners and weights
  struct Source {
    double **search = nullptr;          // partners are candidates near these positions
    double **fit = nullptr;             // the gradient fits offsets of these positions
    bool minimum_image = false;         // fit offsets of ghosts need the minimum image
    const double *volumes = nullptr;    // quadrature volumes of owned and ghost atoms
    // per owned atom: kernel offset = metric * fit offset; partners must then also lie within
    // the support in the search positions
    double **metric = nullptr;
    const class NeighList *list = nullptr;    // candidates, else bins over `search`
    // owned atoms whose rows are rebuilt, nullptr: all; a partial rebuild keeps the old row of
    // an atom whose new one would be ill-conditioned, and clears its flag
    char *only = nullptr;
  };

  CSPHStencil(class LAMMPS *, class FixCSPHPartners *, const CSPH::Kernel &,
              const CSPH::ActiveDims &, const CSPHStencilClient &);

  void set_layout(const CSPHLayout &);
  const CSPHLayout &layout() const { return rows; }
  // the number of rows kept (partial rebuilds only)
  int build(const Source &, const std::string &command);
  void refresh_indices(const std::string &command);
  Row row(int j) const;
  int count(int j) const;
  int capacity() const;    // the most partners any row may hold
  const double *values(int j) const;
  double *values(int j);
  double memory_usage() const;

 private:
  class FixCSPHPartners *store;
  const CSPH::Kernel &kernel;
  const CSPH::ActiveDims &active;
  const CSPHStencilClient &client;
  CSPHLayout rows;
  std::vector<int> offset, index;    // local indices of the partners, by owned atom

  struct Candidate {
    tagint id;
    int index;
    CSPH::Vec3 fit;
    double distance;
  };
  std::vector<Candidate> inside;
  std::vector<int> candidates;
  std::vector<char> is_member;    // client.member of owned and ghost atoms, during a build
  struct Found {                  // the partners of the atom being built
    std::vector<int> index;
    std::vector<CSPH::Vec3> fit;
    std::vector<double> distance;
  } found;
  std::vector<tagint> id_scratch;
  std::vector<double> volume_scratch, weight_scratch;
  std::vector<CSPH::Vec3> gradient_scratch;

  std::unique_ptr<CSPH::CellList> bin_search(const Source &,
                                             std::vector<std::array<double, 3>> &points);
  void gather(int j, const Source &, const std::string &command);
  double store_row(int j, const Source &, const std::string &command, bool keep_poor, bool &stored);
  void warn_ill_conditioned(int, double, tagint, const std::string &command) const;
};

}    // namespace LAMMPS_NS

#endif
