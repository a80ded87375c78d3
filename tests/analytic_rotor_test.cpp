// The analytic rotor's closed forms (stand/analytic_rotor.h) against textbook results for a
// point-mass blade a distance rho outboard of a hinge at offset e: a lag hinge has the
// centrifugal frequency nu^2 = e / rho per rev, a flap hinge nu^2 = 1 + e / rho. And its
// general mechanics (the mass matrix of any deflection, linearized by the Lagrangian's
// structure) against the closed forms for rigid blades, and against the textbook flap
// frequency for a blade on a lag hinge and a flap hinge.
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

AnalyticRotor two_blade_rotor(bool flap) {
  AnalyticRotor r;
  r.hub_inertia = 4e-5;
  r.blades[0] = point_mass_blade({std::sin(0.7), 0, -std::cos(0.7)});
  r.blades[1] = point_mass_blade({-std::sin(0.7), 0, -std::cos(0.7)}, -1);
  for (int k = 0; k < 2; ++k) {
    AnalyticBlade& b = r.blades[k];
    b.second_moment_H += Eigen::Vector3d(1e-6, 4e-6, 2e-7).asDiagonal();
    b.damping = 1e-5;
    if (flap) {
      b.flap = true;
      b.flap_point_H = b.hinge_H;
      b.flap_axis_H = Eigen::Vector3d(0, k == 0 ? 1 : -1, 0);
      b.flap_stiffness = 0;
      b.flap_damping = 0;
    }
  }
  return r;
}

TEST(AnalyticRotor, GeneralMechanicsReproduceTheClosedFormsForRigidBlades) {
  const AnalyticRotor r = two_blade_rotor(false);
  const double spin = -kOmega;  // a rotor turning the other way: the gyroscopic terms change sign
  Eigen::VectorXd q(3);
  q << 0.0, 0.05, -0.03;
  const AnalyticLinearMechanics lm = analytic_linear_mechanics(r, q, spin);
  const BladeTerms t[2] = {blade_terms(r.blades[0], q[1]), blade_terms(r.blades[1], q[2])};
  const double scale = t[0].j_z;
  EXPECT_NEAR(lm.M(0, 0), r.hub_inertia + t[0].j_z + t[1].j_z, 1e-12 * scale);
  for (int k = 0; k < 2; ++k) {
    EXPECT_NEAR(lm.M(0, 1 + k), t[k].coupling, 1e-12 * scale) << k;
    EXPECT_NEAR(lm.M(1 + k, 1 + k), t[k].hinge_inertia, 1e-12 * scale) << k;
    EXPECT_NEAR(lm.centrifugal[1 + k], 0.5 * spin * spin * t[k].dj_z, 1e-6 * std::fabs(0.5 * spin * spin * t[k].dj_z)) << k;
    EXPECT_NEAR(lm.D(0, 1 + k), spin * t[k].dj_z, 1e-6 * std::fabs(spin * t[k].dj_z)) << k;
    EXPECT_NEAR(lm.D(1 + k, 0), -spin * t[k].dj_z, 1e-6 * std::fabs(spin * t[k].dj_z)) << k;
    EXPECT_NEAR(lm.D(1 + k, 1 + k), r.blades[k].damping, 1e-12) << k;
    EXPECT_NEAR(lm.K(1 + k, 1 + k), -0.5 * spin * spin * t[k].ddj_z, 1e-5 * std::fabs(0.5 * spin * spin * t[k].ddj_z)) << k;
  }
  EXPECT_NEAR(lm.M(1, 2), 0.0, 1e-15);
  EXPECT_NEAR(lm.K(1, 2), 0.0, 1e-6 * lm.K(1, 1));
}

// A point mass on a lag hinge and then a flap hinge at offset e (no skew: lag axis along the
// shaft): the flap mode is the textbook nu^2 = 1 + e / rho, and lag and flap, decoupled at
// zero deflection, keep their own frequencies.
TEST(AnalyticRotor, APointMassOnLagAndFlapHingesHasBothCentrifugalFrequencies) {
  AnalyticRotor r = two_blade_rotor(true);
  for (int k = 0; k < 2; ++k) r.blades[k].axis_H = Eigen::Vector3d(0, 0, 1);
  for (int k = 0; k < 2; ++k) {  // a point mass again: no width
    const Eigen::Vector3d& s1 = r.blades[k].first_moment_H;
    r.blades[k].second_moment_H = s1 * s1.transpose() / r.blades[k].mass;
    r.blades[k].damping = 0;
  }
  r.hub_inertia = 1e3;  // held
  const AnalyticLinearMechanics lm = analytic_linear_mechanics(r, Eigen::VectorXd::Zero(5), kOmega);
  // Each tip moves along -z by rho per unit flap (blade 2's flap axis is mirrored).
  const double rise = -kRho;
  const AnalyticModes modes = analytic_modes_of(lm.M, lm.D, lm.K, kOmega, lm.M(0, 1), lm.M(0, 2), rise, rise);
  EXPECT_NEAR(modes.flap_collective.per_rev, std::sqrt(1 + kOffset / kRho), 1e-4);
  EXPECT_NEAR(modes.flap_differential.per_rev, std::sqrt(1 + kOffset / kRho), 1e-4);
  EXPECT_NEAR(modes.differential.per_rev, std::sqrt(kOffset / kRho), 1e-4);
}

}  // namespace
}  // namespace hongsim
