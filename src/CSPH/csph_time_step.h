/* -*- c++ -*- ----------------------------------------------------------
   CSPH package for LAMMPS: corrected smoothed particle hydrodynamics for solids.
   This file is LAMMPS-independent numerics; see src/CSPH/README.
------------------------------------------------------------------------- */

// The stable time step of explicit CSPH, in one place: fix csph/dt sets
//   dt = C min_j (shortest partner distance of j / c_j),   c_j = sqrt(M / rho_0),
// with M the modulus of the fastest wave the operator carries (below), and fix csph/integrate
// warns when a fixed time step exceeds STABLE_COURANT times the same crossing time.
// tools/dispersion computes the exact largest frequency of each operator on periodic lattices
// and the 1-D bar and 2-D plate, and prints the Courant number C* at which the rule becomes
// unstable (doc/src/Howto_csph_dispersion.rst, doc/src/fix_csph_dt.rst).

#ifndef CSPH_TIME_STEP_H
#define CSPH_TIME_STEP_H

#include "csph_material.h"

#include <algorithm>
#include <cmath>

namespace CSPH {

// the smallest critical Courant factor C* measured, at the corners of the 2-D plate with
// support twice the spacing (1.10; the periodic lattices 1.63 to 2.00, the 1-D bar 1.42):
// the rule is stable up to it, and the recommended 0.3 (2-D, 3-D) and 0.5 (1-D) keep margins
// of 3.7 and 2.8 (the bar) (doc/src/fix_csph_dt.rst)
inline constexpr double STABLE_COURANT = 1.10;

// max over the Brillouin zone of the hourglass energy's symbol, n S(k) / tr M, on the lattices
// with support twice the spacing: 4 (line), 5.39 (square), 5.33 (hexagonal), 5.93 (simple
// cubic), 5.91 (fcc); by active directions
inline constexpr double HOURGLASS_SYMBOL_MAX[4] = {0.0, 4.0, 5.4, 6.0};

// The modulus of the fastest wave: the P-wave, raised by the paper's eta stabilisation to the
// zig-zag frequency 4 eta c / spacing (1-D, exact: its modulus is (4 eta)^2 that of the
// P-wave), or the hourglass energy's stiffest mode (omega^2 <= omega_TL^2 + symbol max alpha G
// / rho, so the larger modulus is within sqrt(2) of the frequency).
inline double stiffest_modulus(const Material &law, double hourglass, int dimension,
                               double eta = 0.0)
{
  const double factor = std::max(1.0, 4.0 * eta);
  return std::max(factor * factor * law.wave_modulus(),
                  HOURGLASS_SYMBOL_MAX[dimension] * hourglass * law.hourglass_modulus());
}

// the time a wave of that modulus takes to cross a distance, at density rho (force_to_mass
// converts the units of modulus / density to those of speed squared: LAMMPS's ftm2v)
inline double crossing_time(double distance, double modulus, double density, double force_to_mass)
{
  return distance / std::sqrt(force_to_mass * modulus / density);
}

}    // namespace CSPH

#endif
