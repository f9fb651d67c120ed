/* -*- c++ -*- ----------------------------------------------------------
   CSPH package for LAMMPS: corrected smoothed particle hydrodynamics for solids.
   This file is LAMMPS-independent numerics; see src/CSPH/README.
------------------------------------------------------------------------- */

#ifndef CSPH_HOURGLASS_H
#define CSPH_HOURGLASS_H

#include "csph_linalg.h"

namespace CSPH {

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

}    // namespace CSPH

#endif
