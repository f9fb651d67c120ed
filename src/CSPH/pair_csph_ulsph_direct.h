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

#ifndef LMP_PAIR_CSPH_ULSPH_DIRECT_H
#define LMP_PAIR_CSPH_ULSPH_DIRECT_H

#include "pair_csph_ulsph_form.h"

namespace LAMMPS_NS {

// gradient direct: at an update, the rows of the particles whose stencil has strained past
// `distortion` since their last rebuild are rebuilt among the current neighbours, with kernel
// distances in the smoothed metric of their deformation and F still fitted to the initial
// offsets; per particle it keeps the inverse metric of its last rebuild
class CSPHULDirect : public CSPHULForm {
 public:
  CSPHULDirect(class LAMMPS *, PairCSPH &);
  ~CSPHULDirect() override;
  const char *name() const override { return "direct"; }
  bool parse(const std::string &, const std::string &, int) override;
  static std::vector<std::string> keyword_list() { return {"distortion"}; }
  std::string settings_text() const override;
  void declare(CSPHLayout &) const override;
  void begin_reference() override;
  Rebuilt rebuild() override;
  void compute(int eflag, int vflag) override;
  void write_settings(FILE *) const override;
  void read_settings(FILE *) override;
  double memory_usage() const override;

 protected:
  bool updates() const override { return false; }
  bool every_row() const override { return distortion == 0.0; }
  double list_margin() const override;

 private:
  double distortion;    // rebuild a particle's row past this log-stretch, 0: always
  double **metric;      // of the rebuilt particles (owned)
  char *distorted;      // which owned atoms are rebuilt at this update
  int nmax;
  int mark_distorted();
  void smoothed_metrics();
};

}    // namespace LAMMPS_NS

#endif
