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
PairStyle(csph/contact,PairCSPHContact);
// clang-format on
#else

#ifndef LMP_PAIR_CSPH_CONTACT_H
#define LMP_PAIR_CSPH_CONTACT_H

#include "pair.h"

#include <vector>

namespace LAMMPS_NS {

// Penalty contact between CSPH particles that are not stencil partners (csph_contact.h), a
// sub-style of pair_style hybrid/overlay beside csph/tlsph or csph/ulsph. pair_coeff I J with
// I != J makes the bodies of types I and J separate (no stencil joins them) and lets them
// touch; pair_coeff I I lets distant parts of body I touch (self contact). A pair is visited
// from both of its atoms (full neighbor list); each visit whose own stencil row does not list
// the other atom contributes half the penalty, so that the energy, the forces and the
// exclusion of partners are the same on any number of ranks.
class PairCSPHContact : public Pair {
 public:
  PairCSPHContact(class LAMMPS *);
  ~PairCSPHContact() override;
  void compute(int, int) override;
  void settings(int, char **) override;
  void coeff(int, char **) override;
  void init_style() override;
  double init_one(int, int) override;
  void write_restart(FILE *) override;
  void read_restart(FILE *) override;
  void write_restart_settings(FILE *) override;
  void read_restart_settings(FILE *) override;
  double memory_usage() override;

  // the contact style of this run or nullptr
  static PairCSPHContact *find(class LAMMPS *);
  // min over the group's owned atoms in contact at the last evaluation of CSPH::contact_time
  // for the sum of their contact stiffnesses; 0 when none touches
  double contact_time(int groupbit) const;
  // the largest (d - r) / d of owned atom i's contacts at the last evaluation, 0: none
  double overlap(int i) const { return i < int(largest_overlap.size()) ? largest_overlap[i] : 0.0; }

 private:
  double kappa;              // stiffness factor
  double distance_factor;    // f of the touching distance
  double friction;           // Coulomb coefficient mu, 0: frictionless
  double slip;               // regularisation velocity of the friction, 0: the default
  double slip_used;          // the one of this run
  class PairCSPH *body;
  std::vector<double> spacing_max;        // per type: the largest particle spacing
  std::vector<double> modulus;            // per type: the P-wave modulus of its material
  std::vector<double> self_reach;         // per type with self contact: see started_near()
  std::vector<double> stiffness_sum;      // per owned atom, for the time step
  std::vector<double> largest_overlap;    // per owned atom, see overlap()
  bigint touching;

  void allocate();
  void type_properties();
  double spacing(int i) const;
  double pair_stiffness(int i, int j, double spacing_mean) const;
  bool started_near(int i, int j) const;
  bool partners(int i, int j) const;
  void visit(int i, int j);
};

}    // namespace LAMMPS_NS

#endif
#endif
