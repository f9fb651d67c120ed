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

#include <memory>

namespace LAMMPS_NS {

// Updated Lagrangian CSPH: every N steps the partners and weights are rebuilt in the current
// configuration, by one of three forms (gradient convected, direct or incremental; each its
// own object, pair_csph_ulsph_form.h). This style parses the keywords, counts the updates and
// hands everything else to its form.
class PairCSPHULSPH : public PairCSPH {
 public:
  PairCSPHULSPH(class LAMMPS *);
  ~PairCSPHULSPH() override;
  void settings(int, char **) override;
  void init_style() override;
  double init_one(int, int) override;
  void compute(int, int) override;
  void setup() override;
  void finish() override;
  void write_restart_settings(FILE *) override;
  void read_restart_settings(FILE *) override;
  int pack_forward_comm(int, int *, double *, int, int *) override;
  void unpack_forward_comm(int, int, double *) override;
  int pack_reverse_comm(int, int, double *) override;
  void unpack_reverse_comm(int, int *, double *) override;
  double memory_usage() override;
  void *extract(const char *, int &) override;
  std::string settings_text() const override;
  void deformation_gradient(int i, double *F) const override;
  void forward_deformation() override;
  void plastic_gradient(int i, double *F) const override;
  // the name of the form in use: "convected", "direct" or "incremental"
  const char *form_name() const;
  // the paper's stabilisation parameter, 0 unless gradient incremental with eta
  double stabilisation_eta() const;

 protected:
  bool parse_setting(const std::string &, const std::string &, int) override;
  std::string setting_keywords() const override;
  double default_hourglass_yield() const override;
  struct CSPHLayout layout() const override;
  double stiffest_modulus(int) const override;
  // the form's, if its stencils follow F (CSPHULForm::spacing_follows_deformation), else 0: the
  // shortest partner distance decides
  double continuum_spacing(int) const override;
  void begin_reference() override;
  class CSPHRowRule *row_rule() override;

 private:
  int update_every;    // steps between reference updates, 0: none
  std::unique_ptr<class CSPHULForm> form;
  bigint last_update;    // step of the last reference update
  bigint updates_this_run, rebuilt_this_run, kept_this_run, renewed_this_run;
  bigint added_this_run, dropped_this_run;
  double updates_total, rebuilt_total, renewed_total;    // since the style was created

  void choose_form(const std::string &name);
  void update_reference();
};

}    // namespace LAMMPS_NS

#endif
#endif
