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

/* ----------------------------------------------------------------------
   Contributing authors: CSPH developers
------------------------------------------------------------------------- */

#ifndef LMP_PAIR_CSPH_ULSPH_INCREMENTAL_H
#define LMP_PAIR_CSPH_ULSPH_INCREMENTAL_H

#include "pair_csph_ulsph_form.h"

#include <memory>

namespace LAMMPS_NS {

// gradient incremental: the paper's F = f F_r with the incremental gradient f of the updated
// reference, optionally eta-stabilised (Vidal, Bonet & Huerta 2007); per particle it keeps F_r
// and the volume V_r at the last update, and with eta > 0 the weights of its eta unit
class CSPHULIncremental : public CSPHULForm {
 public:
  CSPHULIncremental(class LAMMPS *, PairCSPH &, const CSPH::Kernel &, const CSPH::ActiveDims &);
  ~CSPHULIncremental() override;
  const char *name() const override { return "incremental"; }
  bool parse(const std::string &, const std::string &, int) override;
  static std::vector<std::string> keyword_list()
  {
    return {"adaptive", "eta", "hscale", "hframe", "scale_support"};
  }
  void check() const override;
  std::string settings_text() const override;
  double eta() const override;
  void declare(CSPHLayout &) const override;
  void begin_reference() override;
  bool due() const override { return adaptive > 0.0 && largest_increment > adaptive; }
  Rebuilt rebuild() override;
  void compute(int eflag, int vflag) override;
  void deformation_gradient(int i, double *F) const override;
  void forward_deformation() override;
  void write_settings(FILE *) const override;
  void read_settings(FILE *) override;
  int pack_forward_comm(int, const int *, double *) override;
  void unpack_forward_comm(int, int, const double *) override;
  int pack_reverse_comm(int, int, double *) override;
  void unpack_reverse_comm(int, const int *, const double *) override;
  double memory_usage() const override;

  // CSPHRowRule: the support scaled with J(F_r)^(1/d) (scale_support), the eta weights
  double support(int j, double type_support) const override;
  void extra_weights(int j, const CSPHBuiltRow &, double *row) override;

 protected:
  bool updates() const override { return adaptive > 0.0; }
  bool bins() const override { return scale_support; }

 private:
  const CSPH::ActiveDims &active;
  double adaptive;       // also update when max |f - I| exceeds this, 0: off
  bool scale_support;    // support scaled with J(F_r)^(1/d) at updates
  std::unique_ptr<class CSPHEtaStabilisation> eta_unit;
  double largest_increment;       // max |f - I| over all processes at the last step
  std::vector<double> volumes;    // V_r of owned and ghost atoms, during an update
  bool stabilised() const;
  void measure_increment();
};

}    // namespace LAMMPS_NS

#endif
