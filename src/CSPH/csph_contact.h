/* -*- c++ -*- ----------------------------------------------------------
   CSPH package for LAMMPS: corrected smoothed particle hydrodynamics for solids.
   This file is LAMMPS-independent numerics; see src/CSPH/README.
------------------------------------------------------------------------- */

// Penalty contact between two particles that are not stencil partners (pair_style
// csph/contact). Particle i of reference volume V_i stands for a cell of spacing
// s_i = V_i^(1/n) (n active directions); two particles touch when their distance r is below
//   d = f (s_i + s_j) / 2,
// the distance of two lattice layers whose surfaces meet (f = 1). The penalty energy
//   U = k (d - r)^2 / 2   for r < d,
// with k = kappa M_ij s^(n-2), M_ij the series (harmonic) combination of the two P-wave
// moduli and s = (s_i + s_j) / 2: a contact layer of thickness s as stiff as kappa times the
// material, so that an overlap of d - r = s p / (kappa M) carries a contact pressure p. The
// force is -dU/dx exactly, so the contact conserves energy and momentum. Optional friction is
// Coulomb's, regularised by a slip velocity v_s (no history, so it restarts exactly):
//   f_t = -mu |f_n| v_t / sqrt(|v_t|^2 + v_s^2),
// which dissipates (f_t . v_t <= 0) and never exceeds mu |f_n|.

#ifndef CSPH_CONTACT_H
#define CSPH_CONTACT_H

#include "csph_time_step.h"

#include <cmath>

namespace CSPH {

// the spacing of a particle of reference volume `volume` with `dimension` active directions
inline double contact_spacing(double volume, int dimension)
{
  return dimension == 1 ? volume : dimension == 2 ? std::sqrt(volume) : std::cbrt(volume);
}

// the penalty stiffness of two materials of P-wave moduli modulus_i, modulus_j at spacing s
inline double contact_stiffness(double kappa, double modulus_i, double modulus_j, double spacing,
                                int dimension)
{
  const double series = 2.0 * modulus_i * modulus_j / (modulus_i + modulus_j);
  return kappa * series * std::pow(spacing, dimension - 2);
}

struct PenaltyContact {
  double energy;          // k (d - r)^2 / 2
  double force_over_r;    // the force on i is force_over_r (x_i - x_j), on j its opposite
  double normal_force;    // k (d - r), the magnitude of that force
};

// the contact of two particles at squared distance r2 with touching distance d and stiffness
// k; false (and nothing written) when they do not touch
inline bool penalty_contact(double k, double d, double r2, PenaltyContact &out)
{
  if (r2 >= d * d || r2 <= 0.0) return false;
  const double r = std::sqrt(r2);
  const double overlap = d - r;
  out.energy = 0.5 * k * overlap * overlap;
  out.normal_force = k * overlap;
  out.force_over_r = out.normal_force / r;
  return true;
}

// the regularised Coulomb friction on i (written to force[3]) for the offset delta = x_i - x_j,
// the relative velocity dv = v_i - v_j and the normal force magnitude
inline void coulomb_friction(double mu, double slip, double normal_force, const double delta[3],
                             const double dv[3], double force[3])
{
  const double r2 = delta[0] * delta[0] + delta[1] * delta[1] + delta[2] * delta[2];
  const double normal_speed = (dv[0] * delta[0] + dv[1] * delta[1] + dv[2] * delta[2]) / r2;
  double tangential[3], t2 = 0.0;
  for (int d = 0; d < 3; d++) {
    tangential[d] = dv[d] - normal_speed * delta[d];
    t2 += tangential[d] * tangential[d];
  }
  const double scale = -mu * normal_force / std::sqrt(t2 + slip * slip);
  for (int d = 0; d < 3; d++) force[d] = scale * tangential[d];
}

// the contact's counterpart of the wave crossing time for a particle of mass m on springs of
// total stiffness k: the leapfrog is stable for dt < 2 sqrt(m / k), and fix csph/dt takes C
// times the smaller of this time and the wave crossing time, so the same C keeps the margin
// STABLE_COURANT / C of the body's operator (csph_time_step.h) for the contact too
// (force_to_mass: LAMMPS's ftm2v)
inline double contact_time(double mass, double stiffness, double force_to_mass)
{
  return 2.0 / STABLE_COURANT * std::sqrt(mass / (force_to_mass * stiffness));
}

}    // namespace CSPH

#endif
