/* -*- c++ -*- ----------------------------------------------------------
   CSPH package for LAMMPS: corrected smoothed particle hydrodynamics for solids.
   This file is LAMMPS-independent numerics; see src/CSPH/README.
------------------------------------------------------------------------- */

// The modulus M of the fastest wave a CSPH operator carries, so that fix csph/dt can take
// dt = C spacing / sqrt(M / rho). tools/dispersion computes the exact largest frequency of each
// operator on the periodic lattices and prints the Courant number at which this rule becomes
// unstable (doc/src/Howto_csph_dispersion.rst).

#ifndef CSPH_TIME_STEP_H
#define CSPH_TIME_STEP_H

#include "csph_material.h"

#include <algorithm>

namespace CSPH {

// max over the Brillouin zone of the hourglass energy's symbol, n S(k) / tr M, on the lattices
// with support twice the spacing: 4 (line), 5.39 (square), 5.33 (hexagonal), 5.93 (simple
// cubic), 5.91 (fcc); by active directions
inline constexpr double HOURGLASS_SYMBOL_MAX[4] = {0.0, 4.0, 5.4, 6.0};

// the P-wave, or the hourglass energy's stiffest mode: omega^2 <= omega_TL^2 + symbol max
// alpha G / rho, so the larger modulus is within sqrt(2) of the frequency
inline double stiffest_modulus(const Material &law, double hourglass, int dimension)
{
  return std::max(law.wave_modulus(),
                  HOURGLASS_SYMBOL_MAX[dimension] * hourglass * law.hourglass_modulus());
}

// the paper's stabilisation raises the zig-zag frequency to 4 eta c / spacing (1-D, exact):
// its modulus is (4 eta)^2 that of the P-wave
inline double stabilised_modulus(const Material &law, double eta)
{
  const double factor = std::max(1.0, 4.0 * eta);
  return factor * factor * law.wave_modulus();
}

}    // namespace CSPH

#endif
