#pragma once
// Named parameter "blade_hinge.frictionloss_nm": the Coulomb friction of the blade grips'
// bearings, MuJoCo's dof_frictionloss of every blade hinge of every rotor. MJCF gives it in
// the blade_hinge default class; the <custom> parameter (which must agree with the class in
// the bundled models) is what overlays change, written into the model at Simulation
// construction. A model without the parameter keeps its MJCF values.
#include <mujoco/mujoco.h>

namespace hongsim {

void apply_blade_hinge_friction(mjModel* m);

}  // namespace hongsim
