#pragma once
// Named mass-property piece "mass_error": the aircraft carries a payload the model does not
// (a heavier sensor, a second battery, mounts added after weighing). A point mass delta_kg
// is added to the airframe body at the aircraft's centre of mass (the airframe subtree's,
// joints at qpos0, after com_offset), so the centre of mass stays where it was and only the
// weight grows. The airframe body's own centre of mass moves onto the combined one; its
// inertia about it is kept (the point mass sits ~2 mm from the body's own centre of mass:
// the omitted parallel-axis terms are < 1e-4 of I). Applied once to the model, before its
// mjData exists; the flight software keeps the nominal mass (mass_error_kg). 0 = off;
// a model without the parameter = 0. Estimate in mjcf/hong_he.xml.
#include <mujoco/mujoco.h>

namespace hongsim {

// Returns true if the model was changed (the caller then recomputes mj_setConst).
bool apply_mass_error(mjModel* m);

// The parameter's value (0 if the model lacks it): what the flight software subtracts to
// get the mass it was configured with.
double mass_error_kg(const mjModel* m);

}  // namespace hongsim
