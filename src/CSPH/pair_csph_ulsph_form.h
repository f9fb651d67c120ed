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

#ifndef LMP_PAIR_CSPH_ULSPH_FORM_H
#define LMP_PAIR_CSPH_ULSPH_FORM_H

#include "csph_stencil.h"
#include "pointers.h"

#include <cstdio>
#include <string>
#include <vector>

namespace LAMMPS_NS {

class PairCSPH;

// One form of the updated Lagrangian of pair style csph/ulsph (gradient direct, incremental or
// convected): its keywords, what it keeps in the partner store (CSPHLayout), its force pass,
// its reference updates, communication and restart settings. Pair csph/ulsph owns one and
// counts the updates; each form owns its own state.
class CSPHULForm : protected Pointers, public CSPHRowRule {
 public:
  CSPHULForm(class LAMMPS *, PairCSPH &);

  virtual const char *name() const = 0;
  // a keyword of this form: true if it is one (and valid), false if not its own
  virtual bool parse(const std::string &key, const std::string &value, int iarg);
  // after all keywords of the pair_style command: defaults that depend on other keywords
  virtual void finish_settings() {}
  // when a run starts: the combinations this form rejects
  virtual void check() const {}
  // the form's keywords and values as a pair_style line gives them
  virtual std::string settings_text() const { return ""; }
  virtual double default_hourglass_yield() const { return 0.0; }
  // the stabilisation parameter that raises the fastest wave (fix csph/dt)
  virtual double eta() const { return 0.0; }
  // whether a plastic particle's stencil is as far across as its F says (fix csph/dt takes
  // the larger of that and its shortest partner distance): true where the rows are refitted in
  // the current positions that F carries them to, not where they keep an old reference
  virtual bool spacing_follows_deformation() const { return false; }
  virtual void declare(CSPHLayout &) const {}
  // the steps between regular updates (pair_style keyword update), 0: none
  void schedule(int every) { update_every = every; }
  // the neighbor list its updates take their candidates from, if any
  void request_list();
  // called before the partners are built in the initial configuration x0
  virtual void begin_reference() {}
  // an update is due regardless of the step count
  virtual bool due() const { return false; }
  struct Rebuilt {
    bigint rows = 0;       // rows of weights rebuilt on all processes
    bigint kept = 0;       // rows kept as they were (their new stencil was ill-conditioned)
    bigint renewed = 0;    // rows whose scalar weights were renewed (renews_weights())
    bigint added = 0;      // partners that joined a row, and that left one (renews_weights())
    bigint dropped = 0;
  };
  // whether its rebuilds keep the scalar weights of the partners that stay, renewing them
  // only past a stretch
  virtual bool renews_weights() const { return false; }
  virtual Rebuilt rebuild() = 0;
  virtual void compute(int eflag, int vflag) = 0;

  // F of atom i (row-major), the gradient its plastic state pairs with, and F to the ghosts
  virtual void deformation_gradient(int i, double *F) const;
  virtual void plastic_gradient(int i, double *F) const;
  virtual void forward_deformation();

  virtual void write_settings(FILE *) const {}
  virtual void read_settings(FILE *) {}
  virtual int pack_forward_comm(int, const int *, double *) { return 0; }
  virtual void unpack_forward_comm(int, int, const double *) {}
  virtual int pack_reverse_comm(int, int, double *) { return 0; }
  virtual void unpack_reverse_comm(int, const int *, const double *) {}
  virtual double memory_usage() const { return 0.0; }

  // how far its candidate lists reach: the largest support and the form's margin
  double list_reach() const;

 protected:
  PairCSPH &pair;
  int update_every;
  // its updates find partners among the atoms within the support of the list, or bin the
  // atoms (a support that may outgrow the list)
  virtual bool updates() const = 0;
  virtual bool every_row() const { return true; }
  virtual bool bins() const { return false; }
  virtual double list_margin() const { return 0.0; }
  bool occasional_list() const;
  const class NeighList *candidates();
  // a double value >= 0 (or > 0 with positive) and finite, else an error naming the keyword
  double nonnegative(const std::string &key, const std::string &value, int iarg,
                     bool positive = false) const;
  void read_values(FILE *, double *, int) const;
};

}    // namespace LAMMPS_NS

#endif
