#include "physics/blade_mass_imbalance.h"

#include "physics/rotor_geometry.h"
#include "sim/params.h"

namespace hongsim {

bool apply_blade_mass_imbalance(mjModel* m) {
  if (!has_param(m, "blade_mass_imbalance.delta_kg")) return false;
  const double delta = param(m, "blade_mass_imbalance.delta_kg");
  if (delta == 0.0) return false;
  const RotorRef rotor1 = find_rotors(m).at(0);
  m->body_mass[rotor1.blades[0].body] += delta;
  return true;
}

}  // namespace hongsim
