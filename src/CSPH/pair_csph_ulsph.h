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

// Updated Lagrangian CSPH: every N steps the partners and weights are rebuilt in the current
// configuration. Default (gradient direct): only for particles whose stencil has stretched
// past a threshold since their last update, with F still fitted to the initial offsets, so
// that F stays the gradient of the motion and the hourglass energy persists. gradient
// incremental: the paper's F = f F_r with the incremental gradient f of the updated reference,
// optionally eta-stabilised with the corrected Hessian (Vidal, Bonet & Huerta 2007).
class PairCSPHULSPH : public PairCSPH {
 public:
  PairCSPHULSPH(class LAMMPS *);
  ~PairCSPHULSPH() override;
  void init_style() override;
  void compute(int, int) override;
  void setup() override;
  void finish() override;
  void write_restart_settings(FILE *) override;
  void read_restart_settings(FILE *) override;
  double particle_support(int) const override;
  void eta_weights(int, const class CSPHBuiltRow &, double *) override;
  int pack_forward_comm(int, int *, double *, int, int *) override;
  void unpack_forward_comm(int, int, double *) override;
  int pack_reverse_comm(int, int, double *) override;
  void unpack_reverse_comm(int, int *, double *) override;
  double memory_usage() override;
  void *extract(const char *, int &) override;

 protected:
  bool parse_setting(const std::string &, const std::string &, int) override;
  std::string setting_keywords() const override;
  void reset_settings() override;
  struct CSPHLayout layout() const override;
  double stiffest_modulus(int) const override;
  void reset_reference() override;

 private:
  int update_every;      // steps between reference updates, 0: none
  double adaptive;       // incremental: update when max |f - I| exceeds this, 0: off
  double distortion;     // direct: rebuild a particle's row past this strain, 0: always
  bool incremental;      // F = f F_r with the incremental gradient (the paper's form)
  bool scale_support;    // incremental: support scaled with J(F_r)^(1/d) at updates
  class CSPHEtaStabilisation *eta_form;
  bigint last_update;    // step of the last reference update
  bigint updates_this_run, rebuilt_this_run;
  bigint kept_this_run;    // rows left as they were: their new stencil was ill-conditioned
  double updates_total, rebuilt_total;    // since the style was created, for extract()
  double largest_increment;               // max |f - I| over all processes at the last step
  double *volume_at_update;               // incremental: V_r per atom (and ghost)
  double **metric;                        // direct: metric of the rebuilt particles (owned)
  char *rebuild;                          // direct: which owned atoms are rebuilt at this update
  int nmax_update;
  enum CommStage { COMM_VOLUME, COMM_DEFGRAD, COMM_ETA } comm_stage;

  void check_settings() const;
  bool occasional_list() const;
  bool update_due() const;
  void update_reference();
  void update_incremental();
  void update_direct();
  int mark_distorted();
  void smoothed_metrics();
  void grow_update_state();
};

}    // namespace LAMMPS_NS

#endif
#endif
