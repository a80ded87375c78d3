#pragma once
// Named mass-property piece "com_offset": the airframe's residual balance error. The model's
// components are placed so that the centre of mass sits on the body origin, midway between
// the rotor axes (the battery is the trim, as on the real aircraft's strap); a real airframe
// is balanced by hand to a few millimetres. The offset (body frame, m) moves the airframe
// body's centre of mass; the inertia about it is kept (m d^2 ~ 1e-5 of I_yy). Applied once
// to the model, before its mjData exists. Estimate in mjcf/hong_he.xml.
#include <mujoco/mujoco.h>

namespace hongsim {

// Returns true if the model was changed (the caller then recomputes mj_setConst).
bool apply_com_offset(mjModel* m);

}  // namespace hongsim
