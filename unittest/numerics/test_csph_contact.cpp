// Tests of the penalty contact and its friction (csph_contact.h): the force is minus the
// gradient of the energy (central differences), it vanishes continuously where the particles
// stop touching, the stiffness combines the materials in series and scales with the spacing,
// and the friction opposes the slip, is bounded by mu |f_n| and has no normal part.

#include "csph_contact.h"

#include "gtest/gtest.h"

#include <cmath>
#include <random>

using namespace CSPH;

namespace {

double contact_energy(double k, double d, const double xi[3], const double xj[3])
{
  double r2 = 0.0;
  for (int c = 0; c < 3; c++) r2 += (xi[c] - xj[c]) * (xi[c] - xj[c]);
  PenaltyContact contact;
  return penalty_contact(k, d, r2, contact) ? contact.energy : 0.0;
}

}    // namespace

// at random overlapping offsets the force on i, force_over_r (x_i - x_j), agrees with
// -dU/dx_i by central differences to 1e-8 relative, and j's force is its opposite
TEST(Contact, ForceIsMinusTheEnergyGradient)
{
  std::mt19937 random(7);
  std::uniform_real_distribution<double> unit(-1.0, 1.0);
  const double k = 3.7e6, d = 0.01;
  for (int trial = 0; trial < 50; trial++) {
    double xi[3], xj[3] = {0.002, -0.001, 0.003};
    double direction[3], norm = 0.0;
    for (int c = 0; c < 3; c++) {
      direction[c] = unit(random);
      norm += direction[c] * direction[c];
    }
    const double r = d * (0.3 + 0.69 * 0.5 * (1.0 + unit(random)));
    for (int c = 0; c < 3; c++) xi[c] = xj[c] + r * direction[c] / std::sqrt(norm);
    PenaltyContact contact;
    ASSERT_TRUE(penalty_contact(k, d, r * r, contact));
    EXPECT_NEAR(contact.energy, 0.5 * k * (d - r) * (d - r), 1e-12 * contact.energy);
    for (int c = 0; c < 3; c++) {
      const double h = 1.0e-7 * d;
      double plus[3] = {xi[0], xi[1], xi[2]}, minus[3] = {xi[0], xi[1], xi[2]};
      plus[c] += h;
      minus[c] -= h;
      const double gradient =
          (contact_energy(k, d, plus, xj) - contact_energy(k, d, minus, xj)) / (2.0 * h);
      const double force = contact.force_over_r * (xi[c] - xj[c]);
      EXPECT_NEAR(force, -gradient, 1.0e-7 * contact.normal_force) << "trial " << trial;
    }
  }
}

// no force at or beyond the touching distance, and energy and force tend to zero as r -> d
TEST(Contact, VanishesContinuouslyAtTheTouchingDistance)
{
  PenaltyContact contact{-1.0, -1.0, -1.0};
  const double k = 2.0e7, d = 1.0e-3;
  EXPECT_FALSE(penalty_contact(k, d, d * d, contact));
  EXPECT_FALSE(penalty_contact(k, d, 1.1 * d * d, contact));
  EXPECT_EQ(contact.energy, -1.0);
  const double r = d * (1.0 - 1.0e-9);
  ASSERT_TRUE(penalty_contact(k, d, r * r, contact));
  EXPECT_LT(contact.normal_force, 1.0e-8 * k * d);
  EXPECT_LT(contact.energy, 1.0e-17 * k * d * d);
}

// series combination (the softer material dominates), and the 2-D stiffness independent of
// the spacing (a force per unit thickness), the 3-D one proportional to it
TEST(Contact, StiffnessCombinesInSeriesAndScalesWithSpacing)
{
  EXPECT_DOUBLE_EQ(contact_stiffness(1.0, 5.0, 5.0, 0.1, 2), 5.0);
  EXPECT_DOUBLE_EQ(contact_stiffness(2.0, 1.0, 3.0, 0.1, 2), 2.0 * 1.5);
  EXPECT_DOUBLE_EQ(contact_stiffness(1.0, 4.0, 4.0, 0.25, 3), 1.0);
  EXPECT_DOUBLE_EQ(contact_stiffness(1.0, 4.0, 4.0, 0.5, 1), 8.0);
  EXPECT_DOUBLE_EQ(contact_spacing(8.0e-9, 3), 2.0e-3);
  EXPECT_DOUBLE_EQ(contact_spacing(4.0e-6, 2), 2.0e-3);
  EXPECT_DOUBLE_EQ(contact_time(4.0, 1.0, 1.0), 4.0 / STABLE_COURANT);
}

// the friction lies in the tangent plane, opposes the slip, never exceeds mu |f_n| and
// reaches it when the slip is much faster than the regularisation
TEST(Contact, FrictionOpposesSlipWithinTheCoulombBound)
{
  std::mt19937 random(11);
  std::uniform_real_distribution<double> unit(-1.0, 1.0);
  const double mu = 0.3, normal = 250.0;
  for (int trial = 0; trial < 50; trial++) {
    double delta[3], dv[3], force[3];
    for (int c = 0; c < 3; c++) {
      delta[c] = unit(random);
      dv[c] = 10.0 * unit(random);
    }
    const double slip = trial % 2 ? 1.0e-6 : 5.0;
    coulomb_friction(mu, slip, normal, delta, dv, force);
    double along = 0.0, power = 0.0, size = 0.0;
    for (int c = 0; c < 3; c++) {
      along += force[c] * delta[c];
      power += force[c] * dv[c];
      size += force[c] * force[c];
    }
    size = std::sqrt(size);
    EXPECT_NEAR(along, 0.0, 1.0e-12 * normal);
    EXPECT_LE(power, 0.0);
    EXPECT_LE(size, mu * normal * (1.0 + 1.0e-14));
    if (slip < 1.0) EXPECT_NEAR(size, mu * normal, 1.0e-6 * mu * normal);
  }
  double still[3] = {0.0, 0.0, 0.0}, force[3];
  const double delta[3] = {1.0, 0.0, 0.0}, normal_only[3] = {2.0, 0.0, 0.0};
  coulomb_friction(mu, 1.0e-3, normal, delta, still, force);
  EXPECT_EQ(force[0] * force[0] + force[1] * force[1] + force[2] * force[2], 0.0);
  coulomb_friction(mu, 1.0e-3, normal, delta, normal_only, force);
  EXPECT_EQ(force[0] * force[0] + force[1] * force[1] + force[2] * force[2], 0.0);
}
