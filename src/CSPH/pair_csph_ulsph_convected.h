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

#ifndef LMP_PAIR_CSPH_ULSPH_CONVECTED_H
#define LMP_PAIR_CSPH_ULSPH_CONVECTED_H

#include "pair_csph_ulsph_form.h"

namespace LAMMPS_NS {

// gradient convected: F = f F_r with every stencil rebuilt in the current configuration at
// every update, the rest offsets of the partners that stay carried forward (csph_convected.h),
// the affine part of each new fit absorbed, and a plastic state pushed forward to every new
// reference. Per particle it keeps F_r, the stretch of its stencil since its weights were
// renewed, its plastic strain at the last rebuild and its hourglass coefficient (renewed with
// the weights); per partner its rest offset and scalar weight.
class CSPHULConvected : public CSPHULForm {
 public:
  CSPHULConvected(class LAMMPS *, PairCSPH &, const CSPH::ActiveDims &);
  const char *name() const override { return "convected"; }
  bool parse(const std::string &, const std::string &, int) override;
  static std::vector<std::string> keyword_list() { return {"reweight", "memory"}; }
  void finish_settings() override;
  std::string settings_text() const override;
  void declare(CSPHLayout &) const override;
  void begin_reference() override;
  Rebuilt rebuild() override;
  void compute(int eflag, int vflag) override;
  void deformation_gradient(int i, double *F) const override;
  void plastic_gradient(int i, double *F) const override;
  void forward_deformation() override;
  bool renews_weights() const override { return true; }
  bool spacing_follows_deformation() const override { return true; }
  void write_settings(FILE *) const override;
  void read_settings(FILE *) override;
  double memory_usage() const override;

  // CSPHRowRule: the rows of its rebuilds are this form's own fit; the first build, a kernel
  // fit in the initial configuration, keeps its offsets and weights as rest offsets and weights
  bool fits_rows() const override { return rebuilding; }
  double support(int j, double type_support) const override;
  // a partner joins only within the support, one that the row has stays up to LEAVE_MARGIN
  // beyond it (the search reaches that far), so that one at its edge does not come and go
  // with every small oscillation; the stencil's gather drops the others
  double join_support(int, double type_support) const override { return type_support; }
  double fit(int j, const CSPHFound &, bool keep_poor, bool &stored) override;
  void extra_weights(int j, const CSPHBuiltRow &, double *row) override;

 protected:
  bool updates() const override { return false; }
  double list_margin() const override;

 private:
  const CSPH::ActiveDims &active;
  double reweight;    // renew the weights past this log-stretch of the stencil, 0: always
  double memory;    // plastic strain over which a flowing particle forgets its residuals, 0: never
  // at the last update on this process: rows whose weights were renewed, partners that joined
  // a row and that left one
  bigint renewed, added, dropped;
  bool rebuilding;
  struct OldRow {    // a row before its rebuild
    std::vector<tagint> ids;
    std::vector<CSPH::Vec3> rest, offsets;
    std::vector<int> index;
    std::vector<double> weights;
    double hourglass_energy;    // at the current positions
  } old;
  std::vector<CSPH::Vec3> rest, offsets, gradients;
  std::vector<double> weights;
  std::vector<int> partners_scratch;
  std::vector<double> renewed_weights, weight_scratch;    // of forget()

  CSPH::Mat3 push_state(int j);
  void keep_row();
  bool convect_row(int j, const CSPHFound &, CSPH::Mat3 &stretch);
  double write_row(int j, const CSPH::Mat3 &stretch, bool required, bool renew);
  double forget(int j, double &coefficient, CSPH::GradientFit &, CSPH::Mat3 &absorbed);
  void rest_kernel_weights(int j, std::vector<double> &out) const;
  double renewed_coefficient(int j, const CSPH::GradientFit &) const;
};

}    // namespace LAMMPS_NS

#endif
