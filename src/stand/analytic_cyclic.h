#pragma once
// The analytic rotor's answer to the cyclic throttle law (issue 13 §2; derivation in
// docs/hinge_dynamics.md §2): K_a and gamma0 in closed form, from equations of its own.
//   - mechanics: the Lagrangian of stand/analytic_rotor.h (hub and two blades on skewed,
//     offset hinges, centrifugal stiffness; with blade_flap, a spring flap hinge on each blade),
//     linearized about the equilibrium with the air's hinge moments, including the Coriolis
//     couplings of a hinge deflected from J_z' = 0 and between lag and flap;
//   - aerodynamics: quasi-steady strip theory in the small-angle form (Johnson, Helicopter
//     Theory, ch. 2 and 5; Leishman, Principles of Helicopter Aerodynamics, ch. 3): per element
//     alpha = theta - U_P/U_T, |U| = U_T, the section's polar (physics/airfoil_polar.h: its
//     lift slope at the operating angle, where the stall blend already bends it), Prandtl's tip
//     loss, uniform momentum inflow, and the first-harmonic inflow of Pitt and Peters in its
//     steady (hover) form lambda_1 = C_1 / lambda_0, as a feedback on the moment. The loads'
//     derivatives are central differences of these closed-form strip loads; no simulator;
//   - the motor: the averaged winding L di/dt + (R + u^2 R_pack) i = u V_oc - k_e omega, the
//     pack seen through the ESC's duty; the law's 1 kHz hold (half a period of delay), the ESC's
//     latency and lag, the encoder's offset and filter delay as phase terms.
// The 1/rev forcing is solved as a frequency response in the hub frame (time-invariant in axial
// flow), and the stand's revolution-averaged moment is the 1/rev part seen from the mount.
// Neglected, so where the stand parts from this the report can name it: the hinges' dry
// friction, stall, the hinge stops, the uniform inflow's 1/rev response, the first-harmonic
// inflow's 2/rev part, the speed's own dependence on A (droop).
#include <complex>

#include <mujoco/mujoco.h>

#include "stand/analytic_rotor.h"

namespace hongsim {

struct AnalyticCyclicOptions {
  bool aerodynamics = true;           // false: the motor drives the mechanics alone (in vacuum)
  bool first_harmonic_inflow = true;  // the Pitt-Peters gradient's feedback (if the model has it)
};

struct AnalyticCyclic {
  double throttle;
  double omega_rad_s;               // steady speed, drive direction
  double thrust_n, shaft_torque_n_m, induced_m_s;
  bool flap = false;                // the blades have flap hinges (physics/blade_flap.h)
  double equilibrium_angle_rad[2];  // hinge angles at the steady state (air and centrifugal)
  double flap_angle_rad[2];         // flap angles there (coning; 0 for rigid blades)
  double k_a_n_m;                   // |revolution-averaged in-plane moment| per unit A
  double gamma0_deg;                // its lag behind the command, in the spin direction
  // 1/rev responses per unit A as phasors on e^{i theta} (theta the rotor angle, so the law's
  // throttle is Re e^{i theta} at phi = 0): the hinges and the hub's speed (drive direction).
  std::complex<double> hinge_response_rad[2], hub_speed_response_rad_s, flap_response_rad[2];
  double moment_without_inflow_feedback_n_m;  // K_a with the first-harmonic inflow held at 0
  AnalyticLagMode collective, differential;  // with the air and the motor (quasi-static)
  AnalyticLagMode flap_collective, flap_differential;  // with flap hinges (else zero)
};

// At throttle C on the stand model (one rotor, axial flow, no cyclic in the steady state).
AnalyticCyclic analytic_cyclic(const mjModel* m, double throttle, const AnalyticCyclicOptions& options = {});

}  // namespace hongsim
