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

#ifdef PAIR_CLASS
// clang-format off
PairStyle(csph/ulsph,PairCSPHULSPH);
// clang-format on
#else

#ifndef LMP_PAIR_CSPH_ULSPH_H
#define LMP_PAIR_CSPH_ULSPH_H

#include "pair_csph.h"

namespace LAMMPS_NS {

// Updated Lagrangian CSPH: the reference configuration is moved to the current one every N
// steps (or when the incremental deformation grows past a threshold), with F = f F_r. With
// eta > 0 the incremental gradient is stabilised with the corrected Hessian (Vidal, Bonet &
// Huerta 2007), which removes the zero-energy modes the standard form (eta = 0) excites.
class PairCSPHULSPH : public PairCSPH {
 public:
  PairCSPHULSPH(class LAMMPS *);
  void settings(int, char **) override;
  void init_style() override;
  void compute(int, int) override;
  void setup() override;
  void finish() override;
  void write_restart_settings(FILE *) override;
  void read_restart_settings(FILE *) override;

 protected:
  bool parse_setting(const std::string &, const std::string &, int) override;
  std::string setting_keywords() const override;
  int weights_per_partner() const override { return eta > 0.0 ? 7 : 3; }
  bool has_history() const override { return true; }
  void extra_weights(int, double, int, const int *, const CSPH::Vec3 *, const double *,
                     const CSPH::Vec3 *, double *) override;
  void reset_reference() override;
  double particle_support(int) const override;

 private:
  int update_every;      // steps between reference updates, 0: none
  double adaptive;       // update when max |f - I| exceeds this, 0: off
  double eta;            // stabilisation parameter, 0: standard updated Lagrangian
  double hscale;         // stabilisation vector h = hscale * support/2 per active direction
  bool local_frame;      // h in each particle's reference partner frame, turned with F_r
  bool scale_support;    // support radius scaled with J(F_r)^(1/d) at updates
  bigint last_update;    // step of the last reference update
  bigint updates_this_run;
  double largest_increment;    // max |f - I| over all processes at the last step
  std::vector<CSPH::Vec3> hessian_scratch, frame_scratch;    // per atom at updates

  bool updates_from_neighbor_list() const;
  bool occasional_list() const;
  bool update_due() const;
  CSPH::Vec3 stabilisation_vector(int, double, int, const int *);
  void update_reference();
};

}    // namespace LAMMPS_NS

#endif
#endif
