/* -*- c++ -*- ----------------------------------------------------------
   CSPH package for LAMMPS: corrected smoothed particle hydrodynamics for solids.
   This file is LAMMPS-independent numerics; see src/CSPH/README.
------------------------------------------------------------------------- */

#ifndef CSPH_MATERIAL_H
#define CSPH_MATERIAL_H

#include "csph_linalg.h"
#include "csph_plasticity.h"

#include <cmath>

namespace CSPH {

// Hyperelastic laws in terms of the deformation gradient F. Energies are per reference volume.
//   LINEAR_VOLUMETRIC: psi = kappa/2 (J-1)^2, sigma = kappa (J-1) I (1-D bar of the paper)
//   NEO_HOOKEAN:       psi = mu/2 (J^-2/3 tr C - 3) + kappa/2 (J-1)^2  (nearly incompressible,
//                      decoupled form of Bonet & Wood)
enum class MaterialModel { LINEAR_VOLUMETRIC, NEO_HOOKEAN, J2_PLASTIC };

struct Material {
  MaterialModel model = MaterialModel::LINEAR_VOLUMETRIC;
  double kappa = 0.0;    // bulk modulus
  double mu = 0.0;       // shear modulus (NEO_HOOKEAN, J2_PLASTIC)
  // J2_PLASTIC: Hencky elasticity (kappa, mu) with J2 plasticity, a state per particle
  // (csph_plasticity.h); the functions below are its elastic response without plastic flow
  double yield = 0.0, hardening = 0.0;

  bool plastic() const { return model == MaterialModel::J2_PLASTIC; }
  J2Plasticity plasticity() const { return {kappa, mu, yield, hardening}; }
  // the response of a J2 material that has not flowed: Hencky elasticity
  ReturnMap elastic_response(const Mat3 &F) const
  {
    return J2Plasticity{kappa, mu, HUGE_VAL, 0.0}.return_map(F, PlasticState());
  }

  double energy_density(const Mat3 &F) const
  {
    if (plastic()) return elastic_response(F).elastic_energy;
    const double J = F.determinant();
    const double volumetric = 0.5 * kappa * (J - 1.0) * (J - 1.0);
    if (model == MaterialModel::LINEAR_VOLUMETRIC) return volumetric;
    const double trace_C = F.squaredNorm();
    return 0.5 * mu * (std::pow(J, -2.0 / 3.0) * trace_C - 3.0) + volumetric;
  }

  // first Piola-Kirchhoff stress P = d psi / d F; J must be positive
  Mat3 first_piola(const Mat3 &F) const
  {
    if (plastic()) return J2Plasticity::first_piola(elastic_response(F), F);
    const double J = F.determinant();
    const Mat3 F_invT = F.inverse().transpose();
    Mat3 P = (kappa * J * (J - 1.0)) * F_invT;
    if (model == MaterialModel::NEO_HOOKEAN) {
      const double trace_C = F.squaredNorm();
      P += (mu * std::pow(J, -2.0 / 3.0)) * (F - (trace_C / 3.0) * F_invT);
    }
    return P;
  }

  Mat3 cauchy(const Mat3 &F) const { return first_piola(F) * F.transpose() / F.determinant(); }

  // the modulus that scales the hourglass energy (csph_hourglass.h): the shear modulus, or
  // the bulk modulus of a material without shear stiffness (the 1-D bar); both are the
  // modulus of the slowest wave the material carries
  double hourglass_modulus() const
  {
    return model != MaterialModel::LINEAR_VOLUMETRIC && mu > 0.0 ? mu : kappa;
  }

  // small-strain P-wave modulus: wave speed c = sqrt(modulus / rho0)
  double wave_modulus() const
  {
    if (model == MaterialModel::LINEAR_VOLUMETRIC) return kappa;
    return kappa + 4.0 * mu / 3.0;
  }
};

// von Mises equivalent of a Cauchy stress
inline double von_mises(const Mat3 &sigma)
{
  const Mat3 deviator = sigma - (sigma.trace() / 3.0) * Mat3::Identity();
  return std::sqrt(1.5 * deviator.squaredNorm());
}

}    // namespace CSPH

#endif
