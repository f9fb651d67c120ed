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
// (PairCSPH::SerialSink) or of one thread (the OPENMP variants). A form says how the gradient
// f that the stencil fits becomes the deformation gradient F and the stress that its weights act
// on: F = f (total Lagrangian, direct updated Lagrangian), F = f F_r (the paper's incremental
// form, and with CSPHEtaForm its eta stabilisation), or the convected form's F = f F_r with
// the plastic state pushed forward to the last reference. HOURGLASS adds the variational
// hourglass penalty (csph_hourglass.h). Form and penalty are template parameters, so that a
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

/* ----------------------------------------------------------------------
   V0 P of a plastic particle at F from its state at the end of the last
   step; the new state and the step's plastic work go into `state`, its
   elastic energy into `energy`
------------------------------------------------------------------------- */

inline CSPH::Mat3 plastic_stress(const CSPH::Material &law, const CSPH::Mat3 &F, double volume,
                                 double *state, double &energy)
{
  const CSPH::Mat3 F_inverse = F.inverse();
  const CSPH::ReturnMap map =
      law.plasticity().return_map(F, F_inverse, CSPH::unpack_plastic(state));
  CSPH::pack_plastic(map.state, volume * map.dissipation, state);
  energy = volume * map.elastic_energy;
  return volume * map.kirchhoff * F_inverse.transpose();
}

// V0 P(F) of a particle, its plastic state (if any) paired with F
inline CSPH::Mat3 material_stress(const CSPH::Material &law, const CSPH::Mat3 &F, double volume,
                                  double *plastic, double &energy)
{
  return law.plastic() ? plastic_stress(law, F, volume, plastic, energy)
                       : CSPH::Mat3(volume * law.first_piola(F));
}

// F = f: the gradient of the total Lagrangian and direct forms
struct CSPHTotalForm {
  int weights_at = CSPHLayout::GRADIENT;
  void correct(int, const CSPHStencilRow &, CSPH::Mat3 &) const {}
  CSPH::Mat3 deformation(const CSPH::Mat3 &f, const double *) const { return f; }
  CSPH::Mat3 stress(const CSPH::Material &law, const CSPH::Mat3 &, const CSPH::Mat3 &F,
                    double volume, const double *, double *plastic, double &energy) const
  {
    return material_stress(law, F, volume, plastic, energy);
  }
  void accumulate(int, const CSPHStencilRow &, const CSPH::Mat3 &) const {}
};

// F = f F_r with F_r at `history` of a particle's values: the stress the incremental weights
// act on is V0 P F_r^T = V_r P_r
struct CSPHHistoryForm : CSPHTotalForm {
  int history = 0;
  CSPH::Mat3 deformation(const CSPH::Mat3 &f, const double *values) const
  {
    return f * CSPH::ConstMapRow(values + history);
  }
  CSPH::Mat3 stress(const CSPH::Material &law, const CSPH::Mat3 &, const CSPH::Mat3 &F,
                    double volume, const double *values, double *plastic, double &energy) const
  {
    return material_stress(law, F, volume, plastic, energy) *
        CSPH::ConstMapRow(values + history).transpose();
  }
};

// the paper's eta stabilisation on the incremental form; its passes run on one thread
struct CSPHEtaForm : CSPHHistoryForm {
  CSPHEtaStabilisation *unit = nullptr;
  void correct(int j, const CSPHStencilRow &row, CSPH::Mat3 &f) const
  {
    unit->correct_gradient(j, row, weights_at, f);
  }
  void accumulate(int j, const CSPHStencilRow &row, const CSPH::Mat3 &stress) const
  {
    unit->accumulate(j, row, weights_at, stress);
  }
};

// F = f F_r for the elastic laws; a plastic state pushed forward to every new reference pairs
// with f, and its Kirchhoff stress tau gives V0 tau f^-T directly
struct CSPHConvectedForm : CSPHHistoryForm {
  CSPH::Mat3 stress(const CSPH::Material &law, const CSPH::Mat3 &f, const CSPH::Mat3 &F,
                    double volume, const double *values, double *plastic, double &energy) const
  {
    if (law.plastic()) return plastic_stress(law, f, volume, plastic, energy);
    return CSPHHistoryForm::stress(law, f, F, volume, values, plastic, energy);
  }
};

// the whole process's share of a pass: atom->f, the pair's energy and virial
struct PairCSPH::SerialSink {
  explicit SerialSink(PairCSPH *owner) :
      pair(owner), forces(owner->atom->f), offsets(owner->offset_scratch)
  {
  }
  PairCSPH *pair;
  double **forces;
  std::vector<double> &offsets;    // partner offsets of the particle in the pass, kept between
                                   // steps so that the pass allocates nothing
  void energy(int j, double value);
  void virial(int j, int m, const CSPH::Vec3 &force, const CSPH::Vec3 &separation);
  void inverted(int j, double J);
};

/* ----------------------------------------------------------------------
   sum_k c w_k |d_k|^2, for the hourglass energy
------------------------------------------------------------------------- */

inline double scaled_squares(const CSPHStencilRow &row, int at, const double *offsets)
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
   one pass per owned member j: f_j, F, stress and energy, then the pair
   forces -/+ (S_j g_jk [+ s c w_jk d_k]) on partner k and on j (ghost forces
   are summed back by reverse communication), so linear momentum is
   conserved exactly
------------------------------------------------------------------------- */

template <class Form, bool HOURGLASS, class Sink>
void PairCSPH::force_pass(const Form &form, int eflag, int from, int to, Sink &sink)
{
  const int *type = atom->type;
  const double *vfrac = atom->vfrac;
  const CSPHLayout &rows = partners->layout();
  std::vector<double> &offsets = sink.offsets;
  // sized once per pass: resizing per particle writes the vector's header, which the threads'
  // scratch vectors share a cache line with
  if (HOURGLASS) offsets.resize(3 * (partners->capacity() + 1));

  for (int j = from; j < to; j++) {
    const CSPHStencil::Row row = partners->row(j);
    if (row.n == 0) continue;
    CSPH::Mat3 f =
        gradient_of<HOURGLASS>(row, atom->x, j, form.weights_at, *active, offsets.data());
    form.correct(j, row, f);
    double *values = partners->values(j);
    const CSPH::Mat3 F = form.deformation(f, values);
    const double J = F.determinant();
    if (!(J > 0.0)) {
      sink.inverted(j, J);
      continue;
    }
    CSPH::MapRow(values + rows.gradient_values()) = f;
    atom->rho[j] = atom->rmass[j] / (J * vfrac[j]);

    const CSPH::Material &law = materials[type[j]];
    double energy = 0.0;
    CSPH::Mat3 stress =
        form.stress(law, f, F, vfrac[j], values, values + rows.plastic_values(), energy);
    if (eflag && !law.plastic()) energy = vfrac[j] * law.energy_density(F);
    double bond_scale = 1.0;
    if (HOURGLASS) {
      const CSPH::ConstMapRow scaled_moment(values + CSPHLayout::SCALED_MOMENT);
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
    form.accumulate(j, row, stress);
    scatter<HOURGLASS>(j, row, stress.data(), form.weights_at, offsets.data(), bond_scale, sink);
  }
}

/* ---------------------------------------------------------------------- */

template <class Form> void PairCSPH::serial_pass(const Form &form, int eflag)
{
  SerialSink sink(this);
  if (partners->layout().hourglass)
    force_pass<Form, true>(form, eflag, 0, atom->nlocal, sink);
  else
    force_pass<Form, false>(form, eflag, 0, atom->nlocal, sink);
}

/* ----------------------------------------------------------------------
   the pair forces of owned member j: p_k = S g_k [+ s c w_k d_k] with the
   weights g_k at `weights_at` (S column-major); -p_k on partner k, +p_k on j
------------------------------------------------------------------------- */

template <bool BONDS, class Sink>
void PairCSPH::scatter(int j, const CSPHStencilRow &row, const double *stress_values,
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
