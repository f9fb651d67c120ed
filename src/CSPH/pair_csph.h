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

#include <string>
#include <vector>

namespace CSPH {
class Kernel;
class ActiveDims;
struct Material;
}    // namespace CSPH

namespace LAMMPS_NS {

// the forms of the deformation gradient that the force pass knows (pair_csph_force_pass.h)
struct CSPHTotalForm;
struct CSPHHistoryForm;
struct CSPHConvectedForm;

// Shared base of the CSPH pair styles: kernel, active directions and hourglass control
// (pair_style arguments), material law and support radius per atom type (pair_coeff), the
// partner stencil, and the force pass. Derived styles implement compute().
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

  // the CSPH pair style of this run, also as a sub-style of pair_style hybrid; errors name
  // `command` when there is none or more than one
  static PairCSPH *instance(class LAMMPS *, const std::string &command);

  // read access for computes, fixes and the forms of the updated Lagrangian
  const CSPH::Material &material(int type) const;
  double support(int type) const { return support_radius[type]; }
  double particle_support(int i) const;    // of atom i's type
  double largest_support() const;
  const CSPH::ActiveDims &active_dims() const { return *active; }
  const CSPH::Kernel &kernel_function() const { return *kernel; }
  const class CSPHStencil &stencil() const { return *partners; }
  class CSPHStencil &stencil() { return *partners; }
  class FixCSPHPartners &store() { return *fix_partners; }
  double hourglass_coefficient() const { return hourglass; }
  // hourglass/yield: the penalty's stress limit over the yield stress, 0: unlimited
  double hourglass_yield_ratio() const { return hourglass_yield; }
  // atom i belongs to the body of this style: its type has CSPH coefficients
  bool member(int i) const;
  // what pair_style csph/contact asks of the stencils built after it: per pair of types
  // (ntypes+1 squared, row-major) 1 where the types are separate bodies that no stencil joins,
  // and per type of a body with self contact (0: none) the initial (x0) distance from which
  // on its particles touch instead of becoming partners
  void set_contact_bodies(const std::vector<char> &separate_types,
                          const std::vector<double> &partner_reach);
  // owned or ghost atoms i and k may be stencil partners (see set_contact_bodies)
  bool bonded(int i, int k) const;
  bool restricts_partners() const { return !separate.empty() || !reach.empty(); }
  // the squared distance of atoms i and k in the initial configuration x0 (closest image)
  double initial_distance_squared(int i, int k) const;
  // the name of this style in messages, also as a sub-style of hybrid
  std::string command() const;
  // whether the last pair_style command gave this keyword
  bool given(const std::string &keyword) const;
  // every setting as a pair_style line would give it, e.g. "kernel cubic active xyz ..."
  virtual std::string settings_text() const;
  // min over the group's members of (shortest current partner distance, or for a plastic
  // particle its continuum_spacing if larger, over the fastest wave speed, the stabilisation's
  // stiffness included); 0 if the group has none. Needs partner indices, i.e. a force
  // evaluation since the last reneighboring.
  double wave_crossing_time(int groupbit) const;
  // deformation gradient of atom i at the last force evaluation, row-major; for ghost atoms
  // after forward_deformation()
  virtual void deformation_gradient(int i, double *F) const;
  virtual void forward_deformation();
  // the plastic state of owned atom i (csph_plasticity.h), nullptr for a material without one,
  // and the gradient it pairs with (the deformation gradient, or the incremental gradient of a
  // form that pushes the state forward at its updates)
  const double *plastic_state(int i) const;
  virtual void plastic_gradient(int i, double *F) const;
  // for the stencil: alpha times the hourglass modulus of owned atom j
  double hourglass_stiffness(int j) const;

  // The per-step force pass of one form over all owned members into atom->f, the energy and
  // the virial (f dot r included); the /omp variants split the threadable forms over threads
  virtual void run_pass(const CSPHTotalForm &, int eflag, int vflag);
  virtual void run_pass(const CSPHHistoryForm &, int eflag, int vflag);
  virtual void run_pass(const CSPHConvectedForm &, int eflag, int vflag);
  // a pass of any form on one thread, without f dot r (pair_csph_force_pass.h)
  template <class Form> void serial_pass(const Form &, int eflag);
  // forces -/+ S g_jk on partner k and atom j for a stress S (column-major) of owned atom j
  void scatter_stress(int j, const double *stress);
  // the virial from f dot r, if this evaluation asks for it (after a serial pass)
  void virial_from_forces()
  {
    if (vflag_fdotr) virial_fdotr_compute();
  }

 protected:
  CSPH::Kernel *kernel;
  CSPH::ActiveDims *active;
  CSPH::Material *materials;                  // per atom type, index 0 unused
  double *support_radius;                     // per atom type
  double hourglass;                           // hourglass coefficient alpha, 0: off
  double hourglass_yield;                     // the penalty's stress limit over the yield stress
  std::vector<double> hourglass_limit;        // per atom type: its non-affine strain limit e_y
                                              // (csph_hourglass.h), 0: unlimited
  std::vector<std::string> settings_given;    // keywords of the last pair_style command
  std::vector<char> separate;                 // see set_contact_bodies(); empty: none
  std::vector<double> reach;                  // see set_contact_bodies(); empty: none
  class FixCSPHPartners *fix_partners;
  class CSPHStencil *partners;
  class CSPHStencilClient *client;

  // hooks for derived styles: extra pair_style keywords, their default hourglass limit, what
  // the partner store holds and the modulus of the fastest wave of a type
  virtual bool parse_setting(const std::string &, const std::string &, int) { return false; }
  virtual std::string setting_keywords() const
  {
    return "kernel, active, hourglass or hourglass/yield";
  }
  virtual double default_hourglass_yield() const;
  virtual struct CSPHLayout layout() const;
  virtual double stiffest_modulus(int type) const;
  virtual double continuum_spacing(int j) const;
  // called before the partners are built in the initial configuration x0, and the rule of
  // that build
  virtual void begin_reference() {}
  virtual class CSPHRowRule *row_rule() { return nullptr; }
  void set_hourglass_limits();

  // the pass of one form over owned atoms from..to-1 into a Sink (pair_csph_force_pass.h)
  template <class Form, bool HOURGLASS, class Sink>
  void force_pass(const Form &, int eflag, int from, int to, Sink &);
  struct SerialSink;

 private:
  void allocate();
  void parse_active(const std::string &, int, bool[3]);
  std::vector<double> offset_scratch;    // SerialSink's partner offsets
  template <bool BONDS, class Sink>
  void scatter(int j, const struct CSPHStencilRow &, const double *stress, int weights_at,
               const double *offsets, double bond_scale, Sink &);
};

}    // namespace LAMMPS_NS

#endif
