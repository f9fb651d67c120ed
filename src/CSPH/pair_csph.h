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

#ifndef LMP_PAIR_CSPH_H
#define LMP_PAIR_CSPH_H

#include "pair.h"

#include "csph_correction.h"
#include "csph_material.h"

#include <utility>
#include <vector>

namespace LAMMPS_NS {

// Shared base of the CSPH pair styles: kernel and active directions (pair_style arguments),
// material law and support radius per atom type (pair_coeff), the reference partner store
// and the map from partner IDs to local indices. Derived styles implement compute().
class PairCSPH : public Pair {
 public:
  PairCSPH(class LAMMPS *);
  ~PairCSPH() override;

  void settings(int, char **) override;
  void coeff(int, char **) override;
  void init_style() override;
  double init_one(int, int) override;
  void setup() override;
  void write_restart(FILE *) override;
  void read_restart(FILE *) override;
  void write_restart_settings(FILE *) override;
  void read_restart_settings(FILE *) override;
  double memory_usage() override;

  // read access for computes and fixes
  const CSPH::Material &material(int type) const { return materials[type]; }
  double support(int type) const { return support_radius[type]; }
  const CSPH::ActiveDims &active_dims() const { return active; }
  class FixCSPHPartners *partner_store() const { return fix_partners; }
  // local indices (closest image) of the partners of owned atom i, valid until reneighboring
  const int *partner_indices(int i) const { return partner_index + partner_offset[i]; }
  // min over the group of (shortest current partner distance / small-strain wave speed);
  // 0 if the group is empty. Needs partner indices, i.e. a force evaluation since the last
  // reneighboring.
  double wave_crossing_time(int groupbit) const;
  // deformation gradient of owned atom i at the last force evaluation, row-major
  const double *deformation_gradient(int i) const { return defgrad[i]; }

 protected:
  CSPH::Kernel kernel;
  CSPH::ActiveDims active;
  std::vector<CSPH::Material> materials;    // per atom type, index 0 unused
  double *support_radius;                   // per atom type
  class FixCSPHPartners *fix_partners;
  double **defgrad;            // per owned atom, 9 values
  double **fstd;               // stabilised: standard incremental gradient per atom (and ghost)
  double **qsum;               // stabilised: sum_j s_jl S_j per atom (and ghost)
  double *volume_at_update;    // updated Lagrangian: volume in the new reference
  double max_increment;        // largest |f - I| in the last force pass on this process
  int comm_stage;
  int nmax_state;

  template <bool HISTORY, bool STABILISED> void force_pass(int eflag, double eta);
  void standard_gradients();
  void stabilisation_forces(double eta);
  CSPH::Mat3 incremental_gradient(int j, bool stabilised, double eta) const;

  int pack_forward_comm(int, int *, double *, int, int *) override;
  void unpack_forward_comm(int, int, double *) override;
  int pack_reverse_comm(int, int, double *) override;
  void unpack_reverse_comm(int, int *, double *) override;

  std::string command() const;
  // hooks for derived styles: extra pair_style keywords, weights and per-atom history
  virtual bool parse_setting(const std::string &, const std::string &, int) { return false; }
  virtual std::string setting_keywords() const { return "kernel or active"; }
  virtual int weights_per_partner() const { return 3; }
  virtual bool has_history() const { return false; }
  // fills weights 3.. of the row of owned atom j from its partners (local indices), their
  // offsets and volumes, and the gradient weights
  virtual void extra_weights(int, double, int, const int *, const CSPH::Vec3 *, const double *,
                             const CSPH::Vec3 *, double *)
  {
  }
  // called before the partners are built in the initial configuration x0
  virtual void reset_reference() {}
  // support radius of owned atom j when its partners are built
  virtual double particle_support(int j) const;
  double largest_support() const;
  void build_partners(double **positions, const double *volumes,
                      const class NeighList *current = nullptr);
  void refresh_partner_indices();
  void grow_state();
  enum CommStage { COMM_GRADIENT, COMM_VOLUME };
  void set_rho(int i, double J) const;

 private:
  int *partner_offset;    // per owned atom, into partner_index
  int *partner_index;
  int maxindex;

  void allocate();
  double store_partners(int, int, const int *, const CSPH::Vec3 *, const double *);
  void warn_ill_conditioned(int, double, tagint) const;
  int find_partners(int, double **, const int *, int, bool, std::vector<int> &,
                    std::vector<CSPH::Vec3> &);
  // per-atom scratch of the partner build, kept to avoid allocations per atom
  struct Candidate {
    tagint id;
    int index;
    CSPH::Vec3 offset;
  };
  std::vector<Candidate> inside_scratch;
  std::vector<int> build_count, build_found, build_candidates;
  std::vector<CSPH::Vec3> build_offsets;
  std::vector<double> volume_scratch;
  std::vector<CSPH::Vec3> weight_scratch;
};

}    // namespace LAMMPS_NS

#endif
