#pragma once
// Named mass-property piece "blade_mass_imbalance": rotor 1's blade 1 is heavier than its
// partner by delta_kg (blade-to-blade mass spread, repair tape, a swapped grip screw). The
// mass is a point at that blade body's centre of mass: body_mass grows, the centre of mass
// and the inertia about it are kept (a point mass at the centre adds none). The rotor's
// centre of mass then sits off the shaft by ~delta r_cm / m_rotor and the spinning rotor
// shakes its mount once per revolution with delta r_cm omega^2. Applied once to the model,
// before its mjData exists. 0 = off; a model without the parameter = 0. Estimate in
// mjcf/rotor.xml.
#include <mujoco/mujoco.h>

namespace hongsim {

// Returns true if the model was changed (the caller then recomputes mj_setConst).
bool apply_blade_mass_imbalance(mjModel* m);

}  // namespace hongsim
