#include "physics/blade_hinge_friction.h"

#include "physics/rotor_geometry.h"
#include "sim/params.h"

namespace hongsim {

void apply_blade_hinge_friction(mjModel* m) {
  if (!has_param(m, "blade_hinge.frictionloss_nm")) return;
  const double friction = param(m, "blade_hinge.frictionloss_nm");
  // The quasi_steady rotor has no hinges: its friction is the one its stand calibration had.
  for (const RotorRef& r : find_rotors(m))
    for (const BladeRef& b : r.blades)
      if (r.has_blades) m->dof_frictionloss[b.hinge_dof] = friction;
}

}  // namespace hongsim
