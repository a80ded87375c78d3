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
  // Flap-compliant blades (physics/blade_flap.h): a spring hinge through flap_point_H about
  // flap_axis_H (hub frame at qpos0; the lead-lag hinge turns both with the blade).
  bool flap = false;
  Eigen::Vector3d flap_point_H = Eigen::Vector3d::Zero(), flap_axis_H = Eigen::Vector3d::Zero();
  double flap_stiffness = 0, flap_damping = 0;  // N m / rad, N m s / rad
};

struct AnalyticRotor {
  double hub_inertia;          // about the spin axis: hub body + the spin joint's armature (bell)
  double hub_damping = 0;      // N m s / rad on the hub's speed (the motor's back-EMF, the drag)
  std::array<AnalyticBlade, 2> blades;
};

// The rotor's parameters as the model states them (body masses and inertias at qpos0; the
// flap hinges' spring and damper from blade_flap.*, as the simulation sets them).
AnalyticRotor analytic_rotor_from_model(const mjModel* m, const RotorRef& rotor);

// The same mechanics for any hinge deflection, with or without flap (docs/hinge_dynamics.md §2,
// "with flap"): generalized coordinates q = (phi, b1, b2) or, with flap, (phi, b1, b2, f1, f2).
// The mass matrix comes from the kinetic energy of each blade as a rigid body turned by its
// lead-lag hinge and then its flap hinge; the linearization about a steady spin from the
// Lagrangian's structure (T does not depend on phi):
//   D_il = spin (dM_i0/dq_l - dM_l0/dq_i)   (gyroscopic, plus the hinges' dampers)
//   K_il = -1/2 spin^2 d2M_00/dq_i dq_l     (centrifugal, plus the flap springs)
//   centrifugal generalized force 1/2 spin^2 dM_00/dq_i,
// derivatives of the closed-form M by central differences. For rigid blades it reproduces the
// closed-form terms of blade_terms (tests/analytic_rotor_test.cpp).
int analytic_coordinates(const AnalyticRotor& rotor);  // 3, or 5 with flap
Eigen::MatrixXd analytic_mass_matrix(const AnalyticRotor& rotor, const Eigen::VectorXd& q);
struct AnalyticLinearMechanics {
  Eigen::MatrixXd M, D, K;      // M q'' + D q' + K q = the other generalized forces
  Eigen::VectorXd centrifugal;  // at q0 (the spring's force included: -K_spring q0)
};
AnalyticLinearMechanics analytic_linear_mechanics(const AnalyticRotor& rotor, const Eigen::VectorXd& q0, double spin_z);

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

// The same for 3 or 5 coordinates. With flap, a mode whose kinetic energy lies more in the flap
// hinges than in the lead-lag hinges is a flap mode: collective when the tips move the same way
// along the shaft (tip_rise_k: a tip's rise per unit flap angle), else differential.
struct AnalyticModes {
  AnalyticLagMode collective{}, differential{}, flap_collective{}, flap_differential{};
};
AnalyticModes analytic_modes_of(const Eigen::MatrixXd& M, const Eigen::MatrixXd& D, const Eigen::MatrixXd& K, double omega_rad_s,
                                double coupling1, double coupling2, double tip_rise1 = 0, double tip_rise2 = 0);

}  // namespace hongsim
