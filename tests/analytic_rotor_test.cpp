// The analytic rotor's closed forms (stand/analytic_rotor.h) against textbook results for a
// point-mass blade a distance rho outboard of a hinge at offset e: a lag hinge has the
// centrifugal frequency nu^2 = e / rho per rev, a flap hinge nu^2 = 1 + e / rho.
#include <gtest/gtest.h>

#include <cmath>

#include "stand/analytic_rotor.h"

namespace hongsim {
namespace {

constexpr double kMass = 0.01, kOffset = 0.02, kRho = 0.08, kOmega = 500;

AnalyticBlade point_mass_blade(const Eigen::Vector3d& axis, double side = 1) {
  AnalyticBlade b;
  b.mass = kMass;
  b.hinge_H = Eigen::Vector3d(side * kOffset, 0, 0);
  b.axis_H = axis.normalized();
  const Eigen::Vector3d r(side * kRho, 0, 0);
  b.first_moment_H = kMass * r;
  b.second_moment_H = kMass * r * r.transpose();
  b.damping = 0;
  return b;
}

TEST(AnalyticRotor, PointMassOnALagHingeHasTheCentrifugalLagFrequency) {
  const AnalyticBlade b = point_mass_blade({0, 0, 1});
  const BladeTerms t = blade_terms(b, 0);
  // J_z(b) = m (e^2 + rho^2 + 2 e rho cos b).
  EXPECT_NEAR(t.j_z, kMass * std::pow(kOffset + kRho, 2), 1e-15);
  EXPECT_NEAR(t.dj_z, 0, 1e-15);
  EXPECT_NEAR(t.ddj_z, -2 * kMass * kOffset * kRho, 1e-15);
  EXPECT_NEAR(t.hinge_inertia, kMass * kRho * kRho, 1e-15);
  EXPECT_NEAR(t.coupling, kMass * kRho * (kOffset + kRho), 1e-15);
  AnalyticRotor r;
  r.hub_inertia = 1e3;  // held
  r.blades = {b, point_mass_blade({0, 0, 1}, -1)};
  const AnalyticLagModes m = analytic_lag_modes(r, kOmega);
  EXPECT_NEAR(m.hub_held.per_rev, std::sqrt(kOffset / kRho), 1e-12);
  EXPECT_NEAR(m.collective.per_rev, std::sqrt(kOffset / kRho), 1e-6);  // a held hub couples nothing
  EXPECT_NEAR(m.differential.per_rev, std::sqrt(kOffset / kRho), 1e-9);
}

TEST(AnalyticRotor, PointMassOnAFlapHingeHasTheCentrifugalFlapFrequency) {
  const BladeTerms t = blade_terms(point_mass_blade({0, 1, 0}), 0);
  // J_z(b) = m (e + rho cos b)^2: the mass rises out of the disc plane.
  EXPECT_NEAR(t.j_z, kMass * std::pow(kOffset + kRho, 2), 1e-15);
  EXPECT_NEAR(t.ddj_z, -2 * kMass * (kOffset + kRho) * kRho, 1e-15);
  EXPECT_NEAR(-t.ddj_z / (2 * t.hinge_inertia), 1 + kOffset / kRho, 1e-12);
  EXPECT_NEAR(t.coupling, 0, 1e-15);  // flapping does not turn the hub
}

// The closed form's derivatives against finite differences of J_z at a skewed hinge.
TEST(AnalyticRotor, DerivativesOfTheShaftInertiaMatchFiniteDifferences) {
  AnalyticBlade b = point_mass_blade({std::sin(0.7), 0, -std::cos(0.7)});
  b.second_moment_H += Eigen::Vector3d(1e-6, 4e-6, 2e-7).asDiagonal();  // a blade with width
  for (double angle : {0.0, 0.1, -0.25}) {
    const double h = 1e-4;
    const BladeTerms t = blade_terms(b, angle), up = blade_terms(b, angle + h), down = blade_terms(b, angle - h);
    EXPECT_NEAR(t.dj_z, (up.j_z - down.j_z) / (2 * h), 1e-10) << angle;
    EXPECT_NEAR(t.ddj_z, (up.j_z - 2 * t.j_z + down.j_z) / (h * h), 1e-7) << angle;
  }
}

}  // namespace
}  // namespace hongsim
