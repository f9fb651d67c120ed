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

// The per-step force computation shared by the CSPH pair styles and their /omp variants, over a
// range of owned members, into a Sink: the forces, energy and virial of the whole process
// (PairCSPH::SerialSink) or of one thread (the OPENMP variants). HISTORY multiplies the
// incremental gradient by each particle's reference deformation F_r (incremental updated
// Lagrangian); ETA adds the stabilisation of Vidal, Bonet & Huerta (2007); HOURGLASS the
// variational hourglass penalty (csph_hourglass.h). All are template parameters so that a
// scene pays only for what it asks for. Not a style header: it may include Eigen.

#ifndef LMP_PAIR_CSPH_FORCE_PASS_H
#define LMP_PAIR_CSPH_FORCE_PASS_H

#include "pair_csph.h"

#include "atom.h"
#include "csph_eta_stabilisation.h"
#include "csph_hourglass.h"
#include "csph_material.h"
#include "csph_stencil.h"

#include <type_traits>
#include <vector>

namespace LAMMPS_NS {

using MapRow = Eigen::Map<CSPH::RowMajor3>;
using ConstMapRow = Eigen::Map<const CSPH::RowMajor3>;

// the whole process's share of a pass: atom->f, the pair's energy and virial
struct PairCSPH::SerialSink {
  explicit SerialSink(PairCSPH *owner) :
      pair(owner), forces(owner->atom->f), offsets(owner->offset_scratch)
  {
  }
  PairCSPH *pair;
  double **forces;
  double increment = 0.0;          // largest |f - I| (adaptive updates)
  std::vector<double> &offsets;    // partner offsets of the particle in the pass, kept between
                                   // steps so that the pass allocates nothing
  void energy(int j, double value);
  void virial(int j, int m, const CSPH::Vec3 &force, const CSPH::Vec3 &separation);
  void inverted(int j, double J);
};

/* ----------------------------------------------------------------------
   f_j = sum_k d_k (x) g_jk with d_k = x_k - x_j in the active directions and
   the identity in held ones; with KEEP the d_k are kept in `offsets` (3 per
   partner) for the scatter
------------------------------------------------------------------------- */

template <bool KEEP, bool PROJECT>
inline void add_offsets_times_weights(const CSPHStencilRow &row, const double *positions,
                                      const CSPH::Vec3 &xj, int weights_at,
                                      const CSPH::Vec3 &moving, double *offsets, CSPH::Mat3 &f)
{
  for (int k = 0; k < row.n; k++) {
    CSPH::Vec3 offset = CSPH::Vec3::Map(positions + 3 * row.index[k]) - xj;
    if (PROJECT) offset = offset.cwiseProduct(moving);
    if (KEEP) CSPH::Vec3::Map(offsets + 3 * k) = offset;
    f.noalias() += offset * CSPH::Vec3::Map(row.gradient(k) + weights_at).transpose();
  }
}

template <bool KEEP>
inline CSPH::Mat3 gradient_of(const CSPHStencil::Row &row, double **x, int j, int weights_at,
                              const CSPH::ActiveDims &active, double *offsets)
{
  const CSPH::Vec3 moving = active.project(CSPH::Vec3::Ones());
  const CSPH::Vec3 xj = CSPH::Vec3::Map(x[j]);
  CSPH::Mat3 f = active.held_identity();
  // the rows of x are contiguous (Memory::create): indexing from the first one saves a
  // dependent pointer load per partner; a 3-d body needs no projection of the offsets
  if (active.count() == 3)
    add_offsets_times_weights<KEEP, false>(row, x[0], xj, weights_at, moving, offsets, f);
  else
    add_offsets_times_weights<KEEP, true>(row, x[0], xj, weights_at, moving, offsets, f);
  return f;
}

/* ----------------------------------------------------------------------
   sum_k c w_k |d_k|^2, for the hourglass energy
------------------------------------------------------------------------- */

inline double scaled_squares(const CSPHStencil::Row &row, int at, const double *offset_values)
{
  double sum = 0.0;
  for (int k = 0; k < row.n; k++)
    sum += row.weight(k, at) * CSPH::Vec3::Map(offset_values + 3 * k).squaredNorm();
  return sum;
}

/* ----------------------------------------------------------------------
   V0 P of a plastic particle from its state at the end of the last step;
   the new state and the step's plastic work go into `state`, its elastic
   energy into `energy`
------------------------------------------------------------------------- */

inline CSPH::Mat3 plastic_stress(const CSPH::Material &law, const CSPH::Mat3 &F, double volume,
                                 double *state, double &energy)
{
  const CSPH::ReturnMap map = law.plasticity().return_map(F, CSPH::unpack_plastic(state));
  CSPH::pack_plastic(map.state, volume * map.dissipation, state);
  energy = volume * map.elastic_energy;
  return volume * CSPH::J2Plasticity::first_piola(map, F);
}

/* ----------------------------------------------------------------------
   one pass per owned member j: f_j, F (= f_j F_r with HISTORY), stress and
   energy, then the pair forces -/+ (S_j g_jk [+ s c w_jk d_k]) on partner k and
   on j (ghost forces are summed back by reverse communication), so linear
   momentum is conserved exactly
------------------------------------------------------------------------- */

template <bool HISTORY, bool ETA, bool HOURGLASS, class Sink>
void PairCSPH::force_pass(int eflag, int from, int to, Sink &sink)
{
  const int *type = atom->type;
  const double *vfrac = atom->vfrac;
  const CSPHLayout &rows = partners->layout();
  const int grad_at = ETA ? rows.eta_weights() : CSPHLayout::GRADIENT;
  std::vector<double> &offsets = sink.offsets;
  // sized once per pass: resizing per particle writes the vector's header, which the threads'
  // scratch vectors share a cache line with
  if (HOURGLASS) offsets.resize(3 * std::max(partners->capacity(), 1));

  for (int j = from; j < to; j++) {
    const CSPHStencil::Row row = partners->row(j);
    if (row.n == 0) continue;
    CSPH::Mat3 f = gradient_of<HOURGLASS>(row, atom->x, j, grad_at, *active, offsets.data());
    if (ETA) eta_unit->correct_gradient(j, row, rows.eta_weights(), f);
    const double *values = partners->values(j);
    const CSPH::Mat3 F = HISTORY ? CSPH::Mat3(f * ConstMapRow(values + rows.history_values())) : f;
    // deformation since the last reference update, for adaptive updates
    if (HISTORY && track_increment)
      sink.increment = std::max(sink.increment, (f - CSPH::Mat3::Identity()).norm());
    const double J = F.determinant();
    if (!(J > 0.0)) {
      sink.inverted(j, J);
      continue;
    }
    MapRow{defgrad[j]} = F;
    if (rows.metric) MapRow(partners->values(j) + rows.last_gradient_values()) = F;
    atom->rho[j] = atom->rmass[j] / (J * vfrac[j]);

    const CSPH::Material &law = materials[type[j]];
    double energy = 0.0;
    // V0 P F_r^T = V_r P_r: the stress that the incremental weights act on
    CSPH::Mat3 stress = law.plastic()
        ? plastic_stress(law, F, vfrac[j], partners->values(j) + rows.plastic_values(), energy)
        : CSPH::Mat3(vfrac[j] * law.first_piola(F));
    if (eflag && !law.plastic()) energy = vfrac[j] * law.energy_density(F);
    if (HISTORY) stress = stress * ConstMapRow(values + rows.history_values()).transpose();
    double bond_scale = 1.0;
    if (HOURGLASS) {
      const ConstMapRow scaled_moment(values + CSPHLayout::SCALED_MOMENT);
      const double strain_limit = hourglass_limit[type[j]];
      if (eflag || strain_limit > 0.0) {
        const CSPH::HourglassLimit limited = CSPH::limit_hourglass(
            CSPH::hourglass_energy(scaled_squares(row, rows.hourglass_weight(), offsets.data()), f,
                                   scaled_moment),
            scaled_moment, strain_limit);
        bond_scale = limited.scale;
        energy += limited.energy;
      }
      stress += bond_scale * CSPH::hourglass_stress(f, scaled_moment);
    }
    if (eflag) sink.energy(j, energy);
    if (ETA) eta_unit->accumulate(j, row, rows.eta_weights(), stress);
    scatter<HOURGLASS>(j, row, stress.data(), grad_at, offsets.data(), bond_scale, sink);
  }
}

/* ----------------------------------------------------------------------
   the pair forces of owned member j: p_k = S g_k [+ s c w_k d_k] with the
   weights g_k at `weights_at` (S column-major); -p_k on partner k, +p_k on j
------------------------------------------------------------------------- */

template <bool BONDS, class Sink>
void PairCSPH::scatter(int j, const CSPHStencil::Row &row, const double *stress_values,
                       int weights_at, const double *offsets, double bond_scale, Sink &sink)
{
  double **x = atom->x;
  // contiguous rows, as in gradient_of; a thread's forces are rows of atom->f too
  double *forces = sink.forces[0];
  const int bond_at = partners->layout().hourglass_weight();
  // a copy, so that the writes to f cannot make the compiler reload it; j's share is summed
  // in registers and written once
  const CSPH::Mat3 stress = Eigen::Map<const CSPH::Mat3>(stress_values);
  CSPH::Vec3 on_j = CSPH::Vec3::Zero();
  // one loop with the virial and one without: the call to the sink in the first would
  // otherwise keep j's share in memory
  const auto each_partner = [&](auto tally_virial) {
    for (int k = 0; k < row.n; k++) {
      const int m = row.index[k];
      CSPH::Vec3 force = stress * CSPH::Vec3::Map(row.gradient(k) + weights_at);
      if (BONDS) force += (bond_scale * row.weight(k, bond_at)) * CSPH::Vec3::Map(offsets + 3 * k);
      for (int d = 0; d < 3; d++) forces[3 * m + d] -= force[d];
      on_j += force;
      if constexpr (decltype(tally_virial)::value)
        sink.virial(j, m, force, CSPH::Vec3::Map(x[j]) - CSPH::Vec3::Map(x[m]));
    }
  };
  if (vflag_global || vflag_atom)
    each_partner(std::true_type());
  else
    each_partner(std::false_type());
  for (int d = 0; d < 3; d++) forces[3 * j + d] += on_j[d];
}

}    // namespace LAMMPS_NS

#endif
