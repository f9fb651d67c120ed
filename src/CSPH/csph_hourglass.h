/* -*- c++ -*- ----------------------------------------------------------
   CSPH package for LAMMPS: corrected smoothed particle hydrodynamics for solids.
   This file is LAMMPS-independent numerics; see src/CSPH/README.
------------------------------------------------------------------------- */

#ifndef CSPH_HOURGLASS_H
#define CSPH_HOURGLASS_H

#include "csph_linalg.h"

#include <algorithm>
#include <cmath>

namespace CSPH {

// the hourglass coefficient alpha unless pair_style says otherwise: the weakest zero-energy
// mode (wave vector pi/spacing along an axis) then oscillates at c_G/spacing, the top of the
// unstabilised 1-D branch c sin(k spacing)/spacing (doc/src/pair_csph_tlsph.rst)
inline constexpr double DEFAULT_HOURGLASS = 0.25;
// in a plastic material the penalty's stress stops at this fraction of the yield stress
// (limit_hourglass below, doc/src/pair_csph_tlsph.rst)
inline constexpr double DEFAULT_HOURGLASS_YIELD = 0.03;

// Variational hourglass control: an energy on the part of each partner offset that the
// particle's deformation gradient does not explain,
//   E_j = 1/2 c_j sum_k w_k |d_k - F_j D_k|^2,   c_j = alpha G V_j n / tr M_j,
// with d_k = x_k - x_j, D_k the fit offsets and w_k, M_j the scalar weights and moment of the
// least-squares gradient (csph_correction.h), G the material's hourglass modulus and n the
// number of active directions. Because F_j is the w-weighted least-squares fit of the d_k to
// the D_k, dE_j/dF_j = 0: the force on partner k is -c_j w_k r_k (and +c_j w_k r_k on j) with
// r_k = d_k - F_j D_k, exactly minus the gradient of E_j. Since w_k D_k = M_j G_k, the force is
//   c_j w_k d_k - (F_j c_j M_j) G_k,
// so the pass that scatters V_j P_j G_k needs only the stress correction -F_j c_j M_j and one
// scalar c_j w_k per partner. E_j vanishes for every affine motion (rigid rotations included),
// is objective and isotropic (no vector of the laboratory), and conserves linear and angular
// momentum. The normalisation by tr M_j / n gives the weakest zero-energy mode of a square or
// cubic lattice (wave vector pi/spacing along one axis) the frequency 2 sqrt(alpha G/rho) /
// spacing in 1-D, 2-D and 3-D alike (doc/src/pair_csph_tlsph.rst). stiffness = alpha G.
inline double hourglass_coefficient(double stiffness, double volume, const Mat3 &moment,
                                    int dimension)
{
  const double trace = moment.trace();
  return trace > 0.0 ? stiffness * volume * dimension / trace : 0.0;
}

// -F c M, to be added to V P before it is applied to the gradient weights G_k
inline Mat3 hourglass_stress(const Mat3 &F, const Mat3 &scaled_moment)
{
  return -F * scaled_moment;
}

// E_j = 1/2 (sum_k c w_k |d_k|^2 - tr(F c M F^T)), exact when F is the least-squares fit
inline double hourglass_energy(double scaled_offsets_sq, const Mat3 &F, const Mat3 &scaled_moment)
{
  return 0.5 * (scaled_offsets_sq - (F * scaled_moment * F.transpose()).trace());
}

// The penalty of a plastic material, limited by its yield stress. A flowing material carries no
// more than its flow stress, and neither should the penalty that stands in for its missing
// stiffness against non-affine motion: the genuine curvature of a plastic flow over one support
// (the mushroomed foot of a Taylor bar) is non-affine too, and a quadratic penalty resists it
// with alpha G times its size. With the rms non-affine strain e = sqrt(2 E_j / tr(c M_j))
// (c M_j = alpha G V_j n M_j / tr M_j, so tr(c M_j) = alpha G V_j n), the limited energy is
//   E_j = tr(c M_j) phi(e),  phi = e^2/2 for e <= e_y, e_y (e - e_y/2) beyond,
// a Huber function of e with e_y = yield / (alpha G): the penalty's stress alpha G e stops at the
// yield stress. It is a function of the positions alone (no state), so the forces stay
// conservative, objective and momentum-conserving; they are the quadratic ones scaled by
// phi'(e)/e = min(1, e_y/e). limit 0: unlimited.
struct HourglassLimit {
  double scale = 1.0;     // multiplies the stress correction and the bond forces
  double energy = 0.0;    // the limited energy
};

inline HourglassLimit limit_hourglass(double quadratic_energy, const Mat3 &scaled_moment,
                                      double strain_limit)
{
  HourglassLimit limited;
  limited.energy = quadratic_energy;
  const double trace = scaled_moment.trace();
  if (strain_limit <= 0.0 || !(trace > 0.0)) return limited;
  const double strain = std::sqrt(std::max(2.0 * quadratic_energy / trace, 0.0));
  if (strain <= strain_limit) return limited;
  limited.scale = strain_limit / strain;
  limited.energy = trace * strain_limit * (strain - 0.5 * strain_limit);
  return limited;
}

}    // namespace CSPH

#endif
