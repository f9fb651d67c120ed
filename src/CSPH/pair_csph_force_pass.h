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

// The loops over partners take two partners at a time, one in each lane of a 2-vector: the
// weights of a row are planes (FixCSPHPartners), so a pair of them loads at once. Each lane sums
// its own partners, and the two sums meet at the end; the order is fixed by the row, so the sums
// are the same on any number of processes and threads.
using Lanes = Eigen::Array2d;

// values k and k + 1 of a plane; past the last partner, 0
inline Lanes lanes(const double *plane, int k, bool both)
{
  return both ? Lanes(Eigen::Map<const Lanes>(plane + k)) : Lanes(plane[k], 0.0);
}

// the partner offsets of a pass: planes of d_x, d_y, d_z, with room for a second lane past the
// last partner
inline int offset_plane(const CSPHStencil::Row &row)
{
  return row.capacity + 1;
}

/* ----------------------------------------------------------------------
   f_j = sum_k d_k (x) g_jk with d_k = x_k - x_j in the active directions and
   the identity in held ones; with KEEP the d_k are kept in `offsets` (planes
   of offset_plane(row) values) for the scatter
------------------------------------------------------------------------- */

template <bool KEEP>
inline CSPH::Mat3 gradient_of(const CSPHStencil::Row &row, double **x, int j, int weights_at,
                              const CSPH::ActiveDims &active, double *offsets)
{
  const CSPH::Vec3 moving = active.project(CSPH::Vec3::Ones());
  // the rows of x are contiguous (Memory::create): indexing from the first one saves a
  // dependent pointer load per partner
  const double *positions = x[0];
  const double *xj = x[j];
  const double *g[3] = {row.plane(weights_at), row.plane(weights_at + 1),
                        row.plane(weights_at + 2)};
  const int stride = offset_plane(row);
  Lanes sum[3][3];
  for (auto &line : sum)
    for (auto &value : line) value.setZero();
  for (int k = 0; k < row.n; k += 2) {
    const bool both = k + 1 < row.n;
    const double *xa = positions + 3 * row.index[k];
    const double *xb = both ? positions + 3 * row.index[k + 1] : xa;
    Lanes d[3], w[3];
    for (int a = 0; a < 3; a++) {
      d[a] = (Lanes(xa[a], xb[a]) - xj[a]) * moving[a];
      if (KEEP) Eigen::Map<Lanes>(offsets + a * stride + k) = d[a];
      w[a] = lanes(g[a], k, both);
    }
    for (int a = 0; a < 3; a++)
      for (int b = 0; b < 3; b++) sum[a][b] += d[a] * w[b];
  }
  CSPH::Mat3 f = active.held_identity();
  for (int a = 0; a < 3; a++)
    for (int b = 0; b < 3; b++) f(a, b) += sum[a][b].sum();
  return f;
}

/* ----------------------------------------------------------------------
   sum_k c w_k |d_k|^2, for the hourglass energy
------------------------------------------------------------------------- */

inline double scaled_squares(const CSPHStencil::Row &row, int at, const double *offsets)
{
  const int stride = offset_plane(row);
  double sum = 0.0;
  for (int k = 0; k < row.n; k++) {
    const double dx = offsets[k], dy = offsets[stride + k], dz = offsets[2 * stride + k];
    sum += row.weight(k, at) * (dx * dx + dy * dy + dz * dz);
  }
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
  if (HOURGLASS) offsets.resize(3 * (partners->capacity() + 1));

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
  const double *S = stress_values;    // column-major
  const double s00 = S[0], s10 = S[1], s20 = S[2], s01 = S[3], s11 = S[4], s21 = S[5], s02 = S[6],
               s12 = S[7], s22 = S[8];
  const double *g[3] = {row.plane(weights_at), row.plane(weights_at + 1),
                        row.plane(weights_at + 2)};
  const double *bonds = BONDS ? row.plane(bond_at) : nullptr;
  const int stride = offset_plane(row);
  // j's share, summed in registers and written once
  Lanes on_x = Lanes::Zero(), on_y = Lanes::Zero(), on_z = Lanes::Zero();
  // one loop with the virial and one without: the call to the sink in the first would
  // otherwise keep j's share in memory
  const auto each_pair = [&](auto tally_virial) {
    const auto apply = [&](int m, double fx, double fy, double fz) {
      forces[3 * m] -= fx;
      forces[3 * m + 1] -= fy;
      forces[3 * m + 2] -= fz;
      if constexpr (decltype(tally_virial)::value)
        sink.virial(j, m, CSPH::Vec3(fx, fy, fz), CSPH::Vec3::Map(x[j]) - CSPH::Vec3::Map(x[m]));
    };
    for (int k = 0; k < row.n; k += 2) {
      const bool both = k + 1 < row.n;
      const Lanes g0 = lanes(g[0], k, both), g1 = lanes(g[1], k, both), g2 = lanes(g[2], k, both);
      Lanes fx = s00 * g0 + s01 * g1 + s02 * g2;
      Lanes fy = s10 * g0 + s11 * g1 + s12 * g2;
      Lanes fz = s20 * g0 + s21 * g1 + s22 * g2;
      if (BONDS) {
        // the second lane's offsets past the last partner are finite, its weight 0
        const Lanes c = bond_scale * lanes(bonds, k, both);
        fx += c * Eigen::Map<const Lanes>(offsets + k);
        fy += c * Eigen::Map<const Lanes>(offsets + stride + k);
        fz += c * Eigen::Map<const Lanes>(offsets + 2 * stride + k);
      }
      apply(row.index[k], fx[0], fy[0], fz[0]);
      if (both) apply(row.index[k + 1], fx[1], fy[1], fz[1]);
      on_x += fx;
      on_y += fy;
      on_z += fz;
    }
  };
  if (vflag_global || vflag_atom)
    each_pair(std::true_type());
  else
    each_pair(std::false_type());
  forces[3 * j] += on_x.sum();
  forces[3 * j + 1] += on_y.sum();
  forces[3 * j + 2] += on_z.sum();
}

}    // namespace LAMMPS_NS

#endif
