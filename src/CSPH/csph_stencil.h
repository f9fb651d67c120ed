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
#include "csph_stencil_row.h"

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
  const double *scalar_weights;    // w_k of the fit (csph_correction.h)
  double hourglass_coefficient;    // c of the hourglass weights c w_k (csph_hourglass.h)
  double support;
  const std::string *command;    // the build's command, for error messages
};

// the partners a build found for one owned atom, in ascending ID order
struct CSPHFound {
  int n;
  const int *index;                 // local indices
  const CSPH::Vec3 *fit_offsets;    // offsets of the fit positions, projected
  const double *distances;          // kernel distances
};

// Where each quantity lives in a partner's row of weights and in a particle's block of values
// of the partner store. Every reader and writer of the store goes through this layout. A form
// of the updated Lagrangian declares how many weights per partner and values per particle it
// keeps, and finds them at form_weights() and form_state().
struct CSPHLayout {
  bool hourglass = false;    // per partner c w_k, per particle c M (csph_hourglass.h)
  bool plastic = false;    // per particle the J2 state (csph_plasticity.h), when a type is plastic
  int form_planes = 0;     // per partner: the weights of the form beside the gradient's
  int form_values = 0;     // per particle: the state of the form

  int per_partner() const { return 3 + int(hourglass) + form_planes; }
  int per_atom() const
  {
    return 9 * int(hourglass) + 9 + form_values + CSPH::PLASTIC_VALUES * int(plastic);
  }
  static constexpr int GRADIENT = 0;
  int hourglass_weight() const { return 3; }
  int form_weights() const { return 3 + int(hourglass); }
  static constexpr int SCALED_MOMENT = 0;
  // the gradient the stencil fitted at the last force evaluation (row-major): the deformation
  // gradient of the total Lagrangian and direct forms, the incremental one of the others
  int gradient_values() const { return 9 * int(hourglass); }
  int form_state() const { return gradient_values() + 9; }
  int plastic_values() const { return form_state() + form_values; }
};

// What a pair style tells the stencil about its particles
class CSPHStencilClient {
 public:
  virtual ~CSPHStencilClient() = default;
  virtual bool member(int i) const = 0;                   // atom i is part of the body
  virtual double support(int j) const = 0;                // support radius of owned atom j
  virtual double hourglass_stiffness(int j) const = 0;    // alpha times its modulus
  // whether some pairs of members may not become partners, and whether atoms j and k may (a
  // partner that the row of j has stays)
  virtual bool restricts_partners() const { return false; }
  virtual bool bonded(int /*j*/, int /*k*/) const { return true; }
};

// How a form of the updated Lagrangian changes a build: the support of a particle, the fit of
// its row (by default the kernel weights of csph_correction.h), and weights of its own after
// the gradient's
class CSPHRowRule {
 public:
  virtual ~CSPHRowRule() noexcept(false) = default;
  virtual double support(int /*j*/, double type_support) const { return type_support; }
  // the support within which an atom that the stored row of j lacks may join it (the partners
  // it has stay within support()); by default the same
  virtual double join_support(int j, double type_support) const { return support(j, type_support); }
  // whether fit() writes the rows instead of the kernel fit
  virtual bool fits_rows() const { return false; }
  // writes the row of owned atom j (CSPHStencil::start_row) and returns the reciprocal
  // condition of its fit; with keep_poor, a row that would be ill-conditioned is left as it
  // was and `stored` cleared
  virtual double fit(int /*j*/, const CSPHFound &, bool /*keep_poor*/, bool & /*stored*/)
  {
    return 0.0;
  }
  // after the kernel fit: the form's planes of the row (planes of the store's capacity)
  virtual void extra_weights(int /*j*/, const CSPHBuiltRow &, double * /*row*/) {}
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
    CSPHRowRule *rule = nullptr;    // the form's changes to the build
  };

  CSPHStencil(class LAMMPS *, class FixCSPHPartners *, const CSPH::Kernel &,
              const CSPH::ActiveDims &, const CSPHStencilClient &);

  void set_layout(const CSPHLayout &);
  const CSPHLayout &layout() const { return rows; }
  // the number of rows kept (partial rebuilds, or a rule that fits rows)
  int build(const Source &, const std::string &command);
  // for a CSPHRowRule that fits rows: the row of weights to fill for owned atom j with these
  // partners, and its hourglass weights and moment from the scalar weights of its fit with the
  // coefficient c of csph_hourglass.h (returned) or a given one; below RCOND_MIN a fit is an
  // error, below RCOND_WARN it is counted as ill-conditioned. start_row makes room for n
  // partners per atom, which may move the store: pointers into it taken before are stale
  double *start_row(int j, int n, const int *partners);
  double write_hourglass(int j, double *row, double volume, const CSPH::Mat3 &moment, int n,
                         const double *scalar_weights);
  void write_scaled_hourglass(int j, double *row, double coefficient, const CSPH::Mat3 &moment,
                              int n, const double *scalar_weights);
  void check_condition(int j, double rcond, int n, const std::string &command) const;
  static constexpr double RCOND_MIN = 1.0e-8;
  static constexpr double RCOND_WARN = 1.0e-4;
  void refresh_indices(const std::string &command);
  Row row(int j) const;
  const tagint *ids(int j) const;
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
  struct SortKey {
    tagint id;
    int index, at;    // the atom, and its candidate in `inside`
  };
  std::vector<SortKey> order;
  // per owned and ghost atom: the position of its ID in the stored row of the atom being
  // built, -1 if none; per position: the candidate in `inside` that is that partner, -1 if none
  std::vector<int> stored_slot, placed;
  void mark_stored_row(int j, bool mark);
  void keep_sorted_inside(int j);
  void keep_found(const Candidate &);
  std::vector<int> candidates;
  std::vector<char> is_member;    // client.member of owned and ghost atoms, during a build
  struct Found {                  // the partners of the atom being built
    std::vector<int> index;
    std::vector<CSPH::Vec3> fit;
    std::vector<double> distance;
  } found;
  std::vector<tagint> id_scratch;
  double support_of(int j, const Source &) const;
  std::vector<double> volume_scratch, weight_scratch;
  std::vector<CSPH::Vec3> gradient_scratch;

  std::unique_ptr<CSPH::CellList> bin_search(const Source &,
                                             std::vector<std::array<double, 3>> &points);
  void gather(int j, const Source &, const std::string &command);
  double store_row(int j, const Source &, const std::string &command, bool keep_poor, bool &stored);
  double kernel_fit(int j, const Source &, const std::string &command, bool keep_poor,
                    bool &stored);
  void warn_ill_conditioned(int, double, tagint, const std::string &command) const;
};

}    // namespace LAMMPS_NS

#endif
