#pragma once
// The independent analytic model of the hinged rotor (issue 13 §2; derivation in
// docs/hinge_dynamics.md). Its own equations, not MuJoCo's: a hub spinning about z carrying rigid
// blades, each on a hinge through point h along axis n (hub frame, at spin angle 0). From the
// kinetic energy of blade i at hinge angle b_i on a hub turning at Omega + phi',
//   T = 1/2 (Omega + phi')^2 (J_hub + sum J_z(b_i)) + (Omega + phi') sum b_i' C(b_i) + 1/2 I_n sum b_i'^2,
// with J_z(b) the blade's inertia about the spin axis, C(b) its coupling and I_n its inertia
// about the hinge, the linearization about the centrifugal equilibrium is
//   J_tot phi'' + sum C_i b_i''                 = 0            (free hub; held: phi = 0)
//   I_n b_i'' + C_i phi'' + c b_i' + K_i b_i     = 0,   K_i = -1/2 Omega^2 J_z''(b_i0).
// So far: the mechanics (centrifugal stiffness, the skewed hinges, the hub's inertia and the
// hinges' damping) and the motor as a damper on the hub (hub_damping, motor_hub_damping).
// The aerodynamics and the 1/rev response (K_a, gamma0) are to come.
// Only the model's parameters are read from MuJoCo (masses, inertias, frames, axes, damping).
#include <array>

#include <Eigen/Core>
#include <mujoco/mujoco.h>

#include "physics/rotor_geometry.h"

namespace hongsim {

struct AnalyticBlade {
  double mass;
  Eigen::Vector3d hinge_H;     // hinge point, hub frame (origin on the spin axis)
  Eigen::Vector3d axis_H;      // hinge axis, unit, hub frame
  Eigen::Vector3d first_moment_H;   // m * (centre of mass - hinge point)
  Eigen::Matrix3d second_moment_H;  // integral of r r^T dm, r from the hinge point
  double damping;              // N m s / rad about the hinge
};

struct AnalyticRotor {
  double hub_inertia;          // about the spin axis: hub body + the spin joint's armature (bell)
  double hub_damping = 0;      // N m s / rad on the hub's speed (the motor's back-EMF, the drag)
  std::array<AnalyticBlade, 2> blades;
};

// The rotor's parameters as the model states them (body masses and inertias at qpos0).
AnalyticRotor analytic_rotor_from_model(const mjModel* m, const RotorRef& rotor);

// The motor's damping of the hub speed at throttle u: back-EMF through the winding and, via the
// ESC's duty, the pack's resistance, k_e^2 / (R + u^2 R_pack) (the motor's electrical time
// constant, L / R = 0.25 ms, is short against the lag mode).
double motor_hub_damping(const mjModel* m, double throttle);

// A blade's inertia about the spin axis, its hub coupling and their derivatives in the hinge
// angle b (closed form).
struct BladeTerms { double j_z, dj_z, ddj_z, coupling, hinge_inertia; };
BladeTerms blade_terms(const AnalyticBlade& b, double angle);

struct AnalyticLagMode {
  double per_rev, damping_ratio;
};
struct AnalyticLagModes {
  double equilibrium_angle[2];    // centrifugal equilibrium of each hinge (rad)
  AnalyticLagMode collective;     // free hub: the mode that moves it
  AnalyticLagMode differential;   // the blades against each other (hub still)
  AnalyticLagMode hub_held;       // the hinges' centrifugal frequency alone
};
AnalyticLagModes analytic_lag_modes(const AnalyticRotor& rotor, double omega_rad_s);

// The lead-lag modes of M q'' + D q' + K q = 0, q = (hub angle, b1, b2), named by their shape
// against the blades' hub couplings (shared with stand/analytic_cyclic.h).
void lag_modes_of(const Eigen::Matrix3d& M, const Eigen::Matrix3d& D, const Eigen::Matrix3d& K, double omega_rad_s,
                  double coupling1, double coupling2, AnalyticLagMode& collective, AnalyticLagMode& differential);

}  // namespace hongsim
