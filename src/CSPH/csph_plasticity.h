/* -*- c++ -*- ----------------------------------------------------------
   CSPH package for LAMMPS: corrected smoothed particle hydrodynamics for solids.
   This file is LAMMPS-independent numerics; see src/CSPH/README.
------------------------------------------------------------------------- */

// Finite-strain J2 plasticity with linear isotropic hardening, multiplicative F = Fe Fp, by
// return mapping in logarithmic strains (Simo 1992; Simo & Hughes, Computational Inelasticity,
// 1998, box 9.1), written in tensors: the return scales the deviator of ln V_e, which shares
// the principal axes of the trial state, so no eigen-decomposition is needed
// (csph_symmetric_functions.h). Elastic law: Hencky, psi = K/2 (tr e)^2 + G |dev e|^2 in the
// logarithmic elastic strain e = ln V_e. The state of a particle is the inverse plastic right
// Cauchy-Green tensor Cp^-1 = (Fp^T Fp)^-1, which lives in the reference configuration (so a
// rigid rotation leaves it alone), and the equivalent plastic strain. The return is exact for
// radial (proportional) paths: a straight path in log strain gives the same state in one step
// as in many. Plastic flow keeps det Cp^-1 = 1 (the return changes only dev e).

#ifndef CSPH_PLASTICITY_H
#define CSPH_PLASTICITY_H

#include "csph_linalg.h"
#include "csph_symmetric_functions.h"

#include <cmath>

namespace CSPH {

struct PlasticState {
  Mat3 cp_inverse = Mat3::Identity();    // (Fp^T Fp)^-1
  double plastic_strain = 0.0;           // equivalent plastic strain, sqrt(2/3) |Ep|
};

struct ReturnMap {
  Mat3 kirchhoff;           // tau = J sigma
  PlasticState state;       // at the end of the step
  double elastic_energy;    // psi(e), per reference volume
  double dissipation;       // plastic work of the step, per reference volume (>= 0)
  bool plastic;             // the step yielded
};

struct J2Plasticity {
  double bulk = 0.0;         // K
  double shear = 0.0;        // G
  double yield = 0.0;        // initial yield stress sigma_y
  double hardening = 0.0;    // linear isotropic hardening modulus H

  double yield_stress(double plastic_strain) const { return yield + hardening * plastic_strain; }

  // the state at deformation F from the state at the end of the last step
  ReturnMap return_map(const Mat3 &F, const PlasticState &last) const
  {
    return return_map(F, F.inverse(), last);
  }

  // the same with F^-1 given: a force pass needs it for the first Piola-Kirchhoff stress too
  ReturnMap return_map(const Mat3 &F, const Mat3 &F_inverse, const PlasticState &last) const
  {
    const Mat3 trial_b = F * last.cp_inverse * F.transpose();
    const Mat3 strain = 0.5 * log_spd(trial_b);    // logarithmic elastic strain, trial
    const double volumetric = strain.trace();
    const Mat3 volumetric_part = (volumetric / 3.0) * Mat3::Identity();
    Mat3 deviatoric = strain - volumetric_part;

    ReturnMap out;
    out.state = last;
    out.plastic = false;
    out.dissipation = 0.0;
    const double trial_norm = 2.0 * shear * deviatoric.norm();    // |dev tau|, trial
    const double radius = std::sqrt(2.0 / 3.0) * yield_stress(last.plastic_strain);
    if (trial_norm > radius) {
      // radial return: |dev tau| - 2 G dgamma = sqrt(2/3) (sigma_y + H (eps_p + sqrt(2/3) dgamma))
      const double increment = (trial_norm - radius) / (2.0 * shear + 2.0 * hardening / 3.0);
      deviatoric *= 1.0 - 2.0 * shear * increment / trial_norm;
      out.state.plastic_strain += std::sqrt(2.0 / 3.0) * increment;
      out.dissipation = increment * 2.0 * shear * deviatoric.norm();
      out.plastic = true;
    }
    out.kirchhoff = (bulk * volumetric) * Mat3::Identity() + (2.0 * shear) * deviatoric;
    out.elastic_energy = 0.5 * bulk * volumetric * volumetric + shear * deviatoric.squaredNorm();
    if (out.plastic) {
      const Mat3 elastic_b = exp_symmetric(2.0 * (deviatoric + volumetric_part));
      out.state.cp_inverse = F_inverse * elastic_b * F_inverse.transpose();
      // keep it symmetric to round-off
      out.state.cp_inverse = 0.5 * (out.state.cp_inverse + out.state.cp_inverse.transpose()).eval();
    }
    return out;
  }

  // first Piola-Kirchhoff stress of a return map at F: P = tau F^-T
  static Mat3 first_piola(const ReturnMap &map, const Mat3 &F)
  {
    return map.kirchhoff * F.inverse().transpose();
  }
};

// A particle's state as stored with its partners (CSPHLayout::plastic_values): Cp^-1 - I
// (row-major, zero initially), the equivalent plastic strain, the plastic work done on it
constexpr int PLASTIC_VALUES = 11;

inline PlasticState unpack_plastic(const double *values)
{
  PlasticState state;
  for (int a = 0; a < 3; a++)
    for (int b = 0; b < 3; b++) state.cp_inverse(a, b) = (a == b) + values[3 * a + b];
  state.plastic_strain = values[9];
  return state;
}

inline void pack_plastic(const PlasticState &state, double work, double *values)
{
  for (int a = 0; a < 3; a++)
    for (int b = 0; b < 3; b++) values[3 * a + b] = state.cp_inverse(a, b) - (a == b);
  values[9] = state.plastic_strain;
  values[10] += work;
}

// the equivalent plastic strain and the plastic work (per particle) of a stored state
inline double plastic_strain(const double *values)
{
  return values[9];
}
inline double plastic_work(const double *values)
{
  return values[10];
}

// A state that pairs with the incremental gradient f of a reference x^r, pushed forward to the
// configuration x = f(x^r) when that becomes the new reference: the elastic left Cauchy-Green
// tensor f Cp^-1 f^T is unchanged, and Cp^-1 <- f Cp^-1 f^T pairs with the new f = I.
inline void push_forward_plastic(const Mat3 &f, double *values)
{
  PlasticState state = unpack_plastic(values);
  state.cp_inverse = f * state.cp_inverse * f.transpose();
  state.cp_inverse = 0.5 * (state.cp_inverse + state.cp_inverse.transpose()).eval();
  pack_plastic(state, 0.0, values);
}

}    // namespace CSPH

#endif
