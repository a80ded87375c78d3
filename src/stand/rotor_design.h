#pragma once
// Variants of a stand rotor's design, made on the loaded model (masses, inertias, joint frames):
// what the honest-emergence checks, the analytic model's equivalence grid and the design map
// (issue 13) vary. Each leaves the model consistent (mj_setConst after a change).
#include <mujoco/mujoco.h>

namespace hongsim {

struct RotorDesign {
  double blade_mass_scale = 1;     // each blade body's mass and inertia
  double bell_inertia_scale = 1;   // the spin joint's armature (the motor's bell)
  double skew_deg = 45;            // hinge axis from the spin axis, in the span-thrust plane
  double hinge_offset_m = 0;       // 0: as built; else the hinge's distance from the shaft
  double hinge_damping_scale = 1;  // the hinges' viscous damping
  double blade_inertia_scale = 1;  // each blade's inertia about its centre of mass, mass kept
                                   // (the mass's spread along the span)
  double hub_inertia_scale = 1;    // the hub body's own inertia (without the bell)
  double stop_deg = 0;             // 0: as built; else the hinges' stops at +-stop_deg
};

// Applies `d` to every rotor of `m` (its values are factors on, or replacements of, the model's).
void apply_rotor_design(mjModel* m, const RotorDesign& d);

// Model variants of the honest-emergence checks.
void lock_blade_hinges(mjModel* m);
void set_hinge_skew(mjModel* m, double skew_deg);

}  // namespace hongsim
