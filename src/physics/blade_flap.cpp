#include "physics/blade_flap.h"

#include <stdexcept>
#include <string>

#include "physics/rotor_geometry.h"
#include "sim/model.h"
#include "sim/params.h"

namespace hongsim {

int blade_flap_joint(const mjModel* m, int rotor_index, int blade) {
  return optional_id(m, mjOBJ_JOINT, "rotor" + std::to_string(rotor_index) + "_blade" + std::to_string(blade + 1) + "_flap");
}

int apply_blade_flap(mjModel* m) {
  const bool on = has_param(m, "blade_flap.enabled") && effect_enabled(m, "blade_flap");
  int joints = 0, blades = 0;
  for (const RotorRef& r : find_rotors(m)) {
    if (!r.has_blades) continue;
    for (int k = 0; k < 2; ++k) {
      ++blades;
      const int j = blade_flap_joint(m, r.index, k);
      if (j < 0) continue;
      ++joints;
      m->jnt_stiffness[j] = param(m, "blade_flap.stiffness_nm_rad");
      m->dof_damping[m->jnt_dofadr[j]] = param(m, "blade_flap.damping_nms_rad");
    }
  }
  if (on && joints != blades)
    throw std::runtime_error("blade_flap.enabled = 1 but the model has no flap joints: the switch changes the model's "
                             "joints, so it is read when the MJCF is loaded (sim/blade_flap_model.h), not from an overlay");
  if (!on && joints > 0)
    throw std::runtime_error("the model has blade flap joints but blade_flap.enabled = 0");
  return joints;
}

}  // namespace hongsim
